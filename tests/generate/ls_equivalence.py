#!/usr/bin/python3
"""Statistical equivalence of two LS generators, for changes that alter the trajectories (bytes no longer compare).

    /usr/bin/python3 tests/generate/ls_equivalence.py --old OLD_GRANPACK --new NEW_GRANPACK [--seeds 20]
        [--n 2000] [--growth-rates 500,0.05,0.001] [--jobs 2] --workdir DIR --out RESULT.tsv

For every binary, growth rate G and seed 1..S: `generate ls`, then `voronoi` and `cna --cutoff 1.255`, both run
with the NEW binary on either packing, so that only the generator differs. Per (G, quantity): z of the means and
the exact two-sample Kolmogorov-Smirnov p. Two verdicts, both fixed before any outcome is seen:
  literal_rule      the issue's rule: every row has |z| < 2 and KS p > 0.01 (no multiplicity control; its
                    false-alarm rate is measured in ls_equivalence_calibration.tsv);
  family_wise_holm  Holm-Bonferroni at family-wise level 0.05 over 2 x rows hypotheses (each row's two-sided
                    normal p of z, and its KS p): passes when none is rejected.
Finished runs in DIR are reused (resume). Exit status follows family_wise_holm: 0 pass, 1 fail, 2 a usage or run
error (one line on stderr).
"""
import argparse
import concurrent.futures
import json
import math
import os
import subprocess
import sys
import time
from dataclasses import dataclass

import h5py
import numpy as np

# The workflow's hashing and its atomic, exclusive writer (docs/io-rules.md), not copies of them.
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "workflow", "scripts"))
from wf import sha256_file, write_text as write_atomic  # noqa: E402

CUTOFF = "1.255"
Z_LIMIT = 2.0
P_LIMIT = 0.01
# The family-wise error rate of the Holm verdict (any dependence between the tests).
ALPHA = 0.05
# P(|Z| >= 2) for a standard normal: the rate of |z| >= 2 outcomes per test under the null.
Z_TAIL = 0.0455
# A q whose pooled mean fraction is below this (~10 of the ~9500 pairs of an N = 2000 packing) is too rare to
# compare; q = 2..5 (Delta's factors) are always compared.
Q_MIN_FRACTION = 1e-3
ALWAYS_Q = (2, 3, 4, 5)
COLUMNS = ("G", "quantity", "n_old", "n_new", "mean_old", "se_old", "mean_new", "se_new", "z", "z_p", "ks_D",
           "ks_p", "pass", "holm_reject")
VERDICTS = ("family_wise_holm", "literal_rule")  # the first sets the exit status


class RunError(Exception):
    """A granpack run failed or printed something unusable: the comparison cannot be made."""


class Parser(argparse.ArgumentParser):
    def error(self, message):
        # One line on stderr and status 2, as for a run error.
        sys.stderr.write(f"ls_equivalence: {message}\n")
        sys.exit(2)


# ---------------------------------------------------------------------------------------------- statistics

def mean_se(values):
    """Mean and standard error (sample sd, divisor n - 1, over sqrt(n))."""
    x = np.asarray(values, dtype=float)
    if x.size < 2:
        raise ValueError("a standard error needs at least 2 values")
    return float(x.mean()), float(x.std(ddof=1) / math.sqrt(x.size))


def z_score(old, new):
    """(mean_new - mean_old) / sqrt(se_old^2 + se_new^2). Two constant samples: 0 if they agree, else +-inf
    (decided on the values, since the means of equal values can differ in the last bit between sizes)."""
    old, new = np.asarray(old, dtype=float), np.asarray(new, dtype=float)
    if np.ptp(old) == 0 and np.ptp(new) == 0:
        return 0.0 if old[0] == new[0] else math.copysign(math.inf, new[0] - old[0])
    (m_old, se_old), (m_new, se_new) = mean_se(old), mean_se(new)
    return (m_new - m_old) / math.hypot(se_old, se_new)


def _ks_checkpoints(x, y):
    """The pooled sample's tie-block ends: (k, i, j) with k = i + j values <= the block's value, i of them
    from x and j from y. The empirical CDFs can only differ there."""
    pooled = sorted([(v, 0) for v in x] + [(v, 1) for v in y])
    points, i = [], 0
    for k, (v, label) in enumerate(pooled, start=1):
        i += label == 0
        if k == len(pooled) or pooled[k][0] != v:
            points.append((k, i, k - i))
    return points


def ks_exact(x, y):
    """Two-sample KS statistic D and its exact p = P(D' >= D) under the null, for these sizes.

    D is kept as the integer m n D = max |i n - j m| so that the comparison with the observed value is exact.
    The p-value counts the lattice paths from (0, 0) to (m, n) (one step per pooled value, in x or in y) whose
    |i n - j m| stays below it at every tie-block end of the observed pooled sample: the permutation
    distribution of D given the tie pattern, the value of enumerating all C(m+n, m) label assignments. Ties
    are counted with >= (the observed value is inside the tail), and integer arithmetic decides equality.
    """
    m, n = len(x), len(y)
    if m == 0 or n == 0:
        raise ValueError("KS needs two non-empty samples")
    if not (np.all(np.isfinite(x)) and np.all(np.isfinite(y))):
        raise ValueError("KS on a non-finite value")
    points = _ks_checkpoints(x, y)
    d_int = max(abs(i * n - j * m) for _, i, j in points)
    block_end = {k for k, _, _ in points}
    paths = [0] * (n + 1)  # paths[j] = paths reaching (i, j) that stayed below d_int, for the current i
    for i in range(m + 1):
        for j in range(n + 1):
            if i == 0 and j == 0:
                paths[0] = 1
                continue
            count = (paths[j] if i > 0 else 0) + (paths[j - 1] if j > 0 else 0)
            if i + j in block_end and abs(i * n - j * m) >= d_int:
                count = 0
            paths[j] = count
    total = math.comb(m + n, m)
    return d_int / (m * n), (total - paths[n]) / total  # int / int: correctly rounded


def z_p_value(z):
    """Two-sided normal p of z, P(|Z| >= |z|) = erfc(|z| / sqrt 2): 0 for an infinite z."""
    return math.erfc(abs(z) / math.sqrt(2))


def compare(old, new):
    """One row's statistics: n, mean and se of either sample, z and its p, KS D and p, the literal pass."""
    m_old, se_old = mean_se(old)
    m_new, se_new = mean_se(new)
    z = z_score(old, new)
    d, p = ks_exact(old, new)
    return {"n_old": len(old), "n_new": len(new), "mean_old": m_old, "se_old": se_old, "mean_new": m_new,
            "se_new": se_new, "z": z, "z_p": z_p_value(z), "ks_D": d, "ks_p": p, "pass": passes(z, p)}


def passes(z, p):
    return abs(z) < Z_LIMIT and p > P_LIMIT


def holm_rejects(pvalues, alpha=ALPHA):
    """Holm's step-down rejections, in the order given: walking up the sorted p, the k-th (k = 0, 1, ...) is
    rejected when p <= alpha / (m - k), and the walk stops at the first that is not. Tied p share one decision
    whatever their order, since the thresholds rise with k."""
    order = sorted(range(len(pvalues)), key=lambda i: pvalues[i])
    rejected = [False] * len(pvalues)
    for k, i in enumerate(order):
        if pvalues[i] > alpha / (len(pvalues) - k):
            break
        rejected[i] = True
    return rejected


def mark_holm(rows, alpha=ALPHA):
    """Set every row's holm_reject: one family of 2 x len(rows) hypotheses (z_p and ks_p of every row)."""
    flags = holm_rejects([p for r in rows for p in (r["z_p"], r["ks_p"])], alpha)
    for r, z_flag, ks_flag in zip(rows, flags[0::2], flags[1::2]):
        r["holm_reject"] = z_flag or ks_flag
    return rows


def verdicts(rows):
    """{verdict: its failing rows as "G/quantity"}; no failing row is a pass. Needs mark_holm first."""
    failing = {"family_wise_holm": lambda r: r["holm_reject"], "literal_rule": lambda r: not r["pass"]}
    return {name: [f"{r['G']}/{r['quantity']}" for r in rows if failing[name](r)] for name in VERDICTS}


def verdict_text(failed):
    return "PASS" if not failed else f"FAIL ({', '.join(failed)})"


# ---------------------------------------------------------------------------------------------- runs

@dataclass(frozen=True)
class Job:
    role: str          # "old" or "new": whose generator
    generator: str     # binary path
    analyser: str      # the NEW binary, for both roles
    stamp: tuple       # (generator sha256, analyser sha256): a record made by other binaries is not reused
    n: int
    growth_rate: str   # repr of the float: round-trips, and names the directory
    seed: int
    directory: str


def run_json(cmd):
    proc = subprocess.run(cmd, capture_output=True, text=True)
    if proc.returncode != 0:
        last = (proc.stderr.strip().splitlines() or ["(no message)"])[-1]
        raise RunError(f"exit {proc.returncode}: {' '.join(cmd)}: {last}")
    try:
        return json.loads(proc.stdout)
    except json.JSONDecodeError as e:
        raise RunError(f"not JSON ({e}): {' '.join(cmd)}") from None


def record_path(job):
    return os.path.join(job.directory, "run.json")


def packing_path(job):
    return os.path.join(job.directory, "x.h5")


def load_record(job):
    """The finished run's record, or None if it is missing, unreadable, made by other binaries or with other
    parameters, or if x.h5 is not the file it was made from."""
    try:
        with open(record_path(job)) as f:
            rec = json.load(f)
        same = (rec["stamp"] == list(job.stamp) and rec["n"] == job.n and rec["seed"] == job.seed
                and rec["growth_rate"] == job.growth_rate)
        return rec if same and sha256_file(packing_path(job)) == rec["x_sha256"] else None
    except (OSError, ValueError, KeyError):
        return None


def run_job(job):
    """Generate, then analyse with the new binary; the record is written last, so it marks a finished run."""
    rec = load_record(job)
    if rec is not None:
        return rec, True
    os.makedirs(job.directory, exist_ok=True)
    x = packing_path(job)
    gen = run_json([job.generator, "generate", "ls", "--n", str(job.n), "--seed", str(job.seed),
                    "--growth-rate", job.growth_rate, "--out", x, "--json", "--quiet"])
    vor = run_json([job.analyser, "voronoi", x, "--out", os.path.join(job.directory, "v.h5"), "--json"])
    cna = run_json([job.analyser, "cna", x, "--cutoff", CUTOFF, "--json"])
    rec = {"stamp": list(job.stamp), "n": job.n, "seed": job.seed, "growth_rate": job.growth_rate,
           "x_sha256": sha256_file(x), "generate": gen, "voronoi": vor, "cna": cna}
    write_atomic(record_path(job), json.dumps(rec, indent=1) + "\n")
    return rec, False


def job_dir(workdir, role, g, seed):
    return os.path.join(workdir, role, f"G{g}", f"seed{seed:03d}")


def make_jobs(args, shas):
    stamps = {"old": (shas["old"], shas["new"]), "new": (shas["new"], shas["new"])}
    bins = {"old": args.old, "new": args.new}
    # Slowest growth first, old and new interleaved: the pool stays full to the end, and either binary's CPU
    # times are taken under the same load.
    return [Job(role, bins[role], args.new, stamps[role], args.n, g, seed, job_dir(args.workdir, role, g, seed))
            for g in sorted(args.growth_rates, key=float)
            for seed in range(1, args.seeds + 1)
            for role in ("old", "new")]


def run_all(jobs, workers):
    """Threads suffice for the pool: the work is in the granpack child processes. Stops at the first error."""
    records, reused = {}, 0
    with concurrent.futures.ThreadPoolExecutor(max_workers=workers) as pool:
        futures = {pool.submit(run_job, job): job for job in jobs}
        try:
            for done, fut in enumerate(concurrent.futures.as_completed(futures), start=1):
                job = futures[fut]
                rec, was_reused = fut.result()
                records[(job.role, job.growth_rate, job.seed)] = rec
                reused += was_reused
                print(f"ls_equivalence: [{done}/{len(jobs)}] {job.role} G={job.growth_rate} seed={job.seed}"
                      + (" (reused)" if was_reused else f" {rec['generate']['cpu_seconds']:.2f} s"),
                      file=sys.stderr)
        except BaseException:
            pool.shutdown(cancel_futures=True)
            raise
    return records, reused


# ---------------------------------------------------------------------------------------------- quantities

def quantities(rec, qs):
    """The compared values of one run: phi_J, k (moment estimate), sigma_v, p(q) for q in qs, Delta."""
    vor, cna = rec["voronoi"], rec["cna"]
    vals = {"phi_J": rec["generate"]["packing_fraction"], "k": vor["k_moment"], "sigma_v": vor["sigma_v"]}
    vals.update({f"p{q}": cna["p"].get(str(q), 0.0) for q in qs})  # a q absent from the JSON had no pair
    vals["Delta"] = cna["delta"]
    bad = [name for name, v in vals.items() if v is None or not math.isfinite(v)]
    if bad:
        raise RunError(f"undefined {', '.join(bad)} at G={rec['growth_rate']} seed={rec['seed']}")
    return vals


def compared_q(recs):
    """q = 2..5, and every other q whose mean fraction over all of this G's runs is at least Q_MIN_FRACTION."""
    present = {int(q) for rec in recs for q in rec["cna"]["p"]}
    kept = {q for q in present
            if sum(rec["cna"]["p"].get(str(q), 0.0) for rec in recs) / len(recs) >= Q_MIN_FRACTION}
    return sorted(kept | set(ALWAYS_Q))


def rows_for(g, records, seeds):
    old = [records[("old", g, s)] for s in seeds]
    new = [records[("new", g, s)] for s in seeds]
    qs = compared_q(old + new)
    vals_old = [quantities(r, qs) for r in old]
    vals_new = [quantities(r, qs) for r in new]
    return [{"G": g, "quantity": name, **compare([v[name] for v in vals_old], [v[name] for v in vals_new])}
            for name in vals_old[0]]


def identical_counts(g, records, workdir, seeds):
    """Seeds whose two packings have equal /positions (h5py), and whose whole .h5 files have equal sha256."""
    positions = files = 0
    for s in seeds:
        old, new = (os.path.join(job_dir(workdir, role, g, s), "x.h5") for role in ("old", "new"))
        with h5py.File(old, "r") as a, h5py.File(new, "r") as b:
            pa, pb = a["positions"][()], b["positions"][()]
        positions += pa.shape == pb.shape and pa.dtype == pb.dtype and bool(np.array_equal(pa, pb))
        files += records[("old", g, s)]["x_sha256"] == records[("new", g, s)]["x_sha256"]
    return positions, files


def speed(g, records, seeds):
    """Per role: sums of the generator's cpu_seconds and collisions, and the runs that did not jam (evidence,
    not a test)."""
    def totals(role):
        gens = [records[(role, g, s)]["generate"] for s in seeds]
        return (sum(r["cpu_seconds"] for r in gens), sum(r["collisions"] for r in gens),
                sum(r["stop_reason"] != "jammed" for r in gens))
    return totals("old"), totals("new")


# ---------------------------------------------------------------------------------------------- output

def fmt(v):
    if isinstance(v, bool):
        return "yes" if v else "no"
    if isinstance(v, float):
        return repr(v)  # 17 significant digits where needed; inf as "inf"
    return str(v)


def header(args, shas, rows, ident, speeds):
    tests = len(rows)
    found = verdicts(rows)
    lines = [
        "LS statistical equivalence: old generator against new (tests/generate/ls_equivalence.py)",
        f"N = {args.n}, seeds 1..{args.seeds}, growth rates G = {', '.join(args.growth_rates)} (box sides per "
        "unit time); periodic packings, lengths in sphere diameters d, volumes in d^3",
        f"old granpack: {args.old} sha256 {shas['old']}",
        f"new granpack: {args.new} sha256 {shas['new']}",
        "only the generator differs: voronoi and cna (cutoff 1.255 d) of both samples run with the NEW binary",
        "quantities: phi_J = generate packing_fraction; k = voronoi k_moment = (Vbar - Vmin)^2 / sigma_v^2 (the "
        "moment estimate, not k_mle); sigma_v = voronoi sigma_v; pQ = cna p[Q] (0 when absent), for q = 2..5 "
        f"and any q of pooled mean >= {Q_MIN_FRACTION:g}; Delta = cna delta = p3 p5 / (p2 p4)",
        "z = (mean_new - mean_old) / sqrt(se_old^2 + se_new^2), se = sample sd / sqrt(n); z_p = erfc(|z| / "
        "sqrt 2), its two-sided normal p; KS p exact for these sizes, permutation distribution given the ties, "
        "P(D' >= D)",
        f"literal_rule (the issue's): a row passes (column pass) when |z| < {Z_LIMIT:g} and KS p > {P_LIMIT:g}; "
        "the change passes when every row does",
        f"family_wise_holm (sets the exit status: 0 pass, 1 fail): Holm-Bonferroni step-down at family-wise level "
        f"{ALPHA:g} over {2 * tests} hypotheses, z_p and ks_p of each of the {tests} rows (valid under any "
        "dependence when each p is; z_p is a normal approximation at these sizes); holm_reject = either of the "
        "row's two is rejected; the change passes when none is",
        f"rows: {tests}; expected |z| >= 2 outcomes under the null if independent: {Z_TAIL * tests:.2f} "
        f"({Z_TAIL} per test), and KS p <= {P_LIMIT:g}: at most {P_LIMIT * tests:.2f}; the tests are correlated "
        "(the p(q) sum to 1, Delta is made of them, k and sigma_v and phi_J all follow the volumes)",
    ]
    for g in args.growth_rates:
        pos, files = ident[g]
        (cpu_o, col_o, stuck_o), (cpu_n, col_n, stuck_n) = speeds[g]
        lines.append(f"G = {g}: byte-identical packings {pos}/{args.seeds} (/positions), {files}/{args.seeds} "
                     f"(whole file sha256); not jammed (stop_reason): old {stuck_o}, new {stuck_n}; generator "
                     f"CPU s old {cpu_o:.2f} new {cpu_n:.2f} (ratio old/new {cpu_o / cpu_n:.3f}), collisions "
                     f"old {col_o} new {col_n} (speed evidence, not a test)")
    lines += [f"verdict {name}: {verdict_text(found[name])}" for name in VERDICTS]
    return "".join(f"# {line}\n" for line in lines)


def write_tsv(path, head, rows):
    body = "\t".join(COLUMNS) + "\n" + "".join("\t".join(fmt(r[c]) for c in COLUMNS) + "\n" for r in rows)
    write_atomic(path, head + body)


def summary(args, rows, ident, elapsed_note):
    found = verdicts(rows)
    pos = sum(ident[g][0] for g in args.growth_rates)
    runs = args.seeds * len(args.growth_rates)
    trivial = " (all byte-identical: the comparison is trivially passed)" if pos == runs else ""
    worst_z = max(abs(r["z"]) for r in rows)
    least_p = min(r["ks_p"] for r in rows)
    text = "; ".join(f"{name} {verdict_text(found[name])}" for name in VERDICTS)
    return (f"ls_equivalence: {text}; {len(rows) - len(found['literal_rule'])}/{len(rows)} rows pass the literal "
            f"rule; N = {args.n}, {args.seeds} seeds, G = {','.join(args.growth_rates)}; max |z| {worst_z:.2f}, "
            f"min KS p {least_p:.3g}; byte-identical packings {pos}/{runs}{trivial}; {elapsed_note}")


# ---------------------------------------------------------------------------------------------- main

def g_text(g):
    """The shortest text that round-trips, less a trailing ".0": passed to granpack, and names directories."""
    text = repr(g)
    return text[:-2] if text.endswith(".0") else text


def parse_args(argv):
    ap = Parser(description=__doc__.splitlines()[0],
                epilog=f"Verdicts: family_wise_holm (Holm-Bonferroni, family-wise level {ALPHA:g}, over each row's "
                       f"z and KS p) and the issue's literal_rule (every row |z| < {Z_LIMIT:g} and KS p > "
                       f"{P_LIMIT:g}), both printed. Exit status follows family_wise_holm: 0 pass, 1 fail, 2 a "
                       "usage or run error.")
    ap.add_argument("--old", required=True, help="granpack binary before the change")
    ap.add_argument("--new", required=True, help="granpack binary after the change (also runs the analyses)")
    ap.add_argument("--seeds", type=int, default=20, help="seeds 1..S per binary and growth rate (default 20)")
    ap.add_argument("--n", type=int, default=2000, help="spheres per packing (default 2000)")
    ap.add_argument("--growth-rates", default="500,0.05,0.001", help="comma-separated G (default: %(default)s)")
    ap.add_argument("--jobs", type=int, default=2, help="runs at a time (default 2)")
    ap.add_argument("--workdir", required=True, help="packings and run records; reused on a rerun")
    ap.add_argument("--out", required=True, help="the result table (TSV, written atomically)")
    args = ap.parse_args(argv)
    try:
        rates = [float(g) for g in args.growth_rates.split(",")]
    except ValueError:
        ap.error(f"--growth-rates: not a list of numbers: {args.growth_rates}")
    if not all(math.isfinite(g) and g > 0 for g in rates) or len(set(rates)) != len(rates):
        ap.error(f"--growth-rates: need distinct positive numbers: {args.growth_rates}")
    args.growth_rates = [g_text(g) for g in rates]
    if args.seeds < 2:
        ap.error("--seeds: at least 2 (a standard error needs two values)")
    if args.n < 2 or args.jobs < 1:
        ap.error("--n must be at least 2 and --jobs at least 1")
    for name in ("old", "new"):
        path = os.path.abspath(getattr(args, name))  # a bare name would be looked up in PATH
        if not (os.path.isfile(path) and os.access(path, os.X_OK)):
            ap.error(f"--{name}: not an executable file: {path}")
        setattr(args, name, path)
    if not os.path.isdir(os.path.dirname(os.path.abspath(args.out))):
        ap.error(f"--out: no such directory for {args.out}")  # before the runs, not after them
    return args


def main(argv=None):
    args = parse_args(sys.argv[1:] if argv is None else argv)
    shas = {"old": sha256_file(args.old), "new": sha256_file(args.new)}
    seeds = range(1, args.seeds + 1)
    start = time.monotonic()
    try:
        records, reused = run_all(make_jobs(args, shas), args.jobs)
        rows = mark_holm([row for g in args.growth_rates for row in rows_for(g, records, seeds)])
        ident = {g: identical_counts(g, records, args.workdir, seeds) for g in args.growth_rates}
        speeds = {g: speed(g, records, seeds) for g in args.growth_rates}
        write_tsv(args.out, header(args, shas, rows, ident, speeds), rows)
    except (RunError, OSError) as e:
        sys.stderr.write(f"ls_equivalence: {e}\n")
        return 2
    except KeyError as e:
        sys.stderr.write(f"ls_equivalence: a granpack JSON lacks the key {e}\n")
        return 2
    note = f"{len(records) - reused} runs made, {reused} reused, {time.monotonic() - start:.0f} s wall; {args.out}"
    print(summary(args, rows, ident, note))
    for g in args.growth_rates:
        (cpu_o, col_o, _), (cpu_n, col_n, _) = speeds[g]
        print(f"ls_equivalence: G = {g}: CPU s old/new {cpu_o:.2f}/{cpu_n:.2f} = {cpu_o / cpu_n:.3f}; "
              f"collisions old {col_o} new {col_n}")
    return 0 if not verdicts(rows)["family_wise_holm"] else 1


if __name__ == "__main__":
    sys.exit(main())
