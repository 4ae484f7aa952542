#!/usr/bin/python3
"""False-alarm rate and power of the two verdicts of tests/generate/ls_equivalence.py, by replicated experiments.

    /usr/bin/python3 tests/generate/ls_equivalence_calibrate.py --bin BIN --workdir DIR --out TSV
        [--replicates 40] [--n 300] [--jobs 2]

Replicate r compares BIN on seed block 2r (OLD) with a NEW generator on block 2r + 1 (blocks of 20 seeds, all
disjoint) at G = 500, 0.05, 0.001, with ls_equivalence.py's own functions (the same rows, p-values and verdicts):
  null     NEW = BIN itself: every failure is a false alarm;
  epc21    NEW = BIN with --events-per-cycle 21 (velocities rescaled after 21 N events, not 20 N);
  maxp1e6  NEW = BIN with --max-pressure 1e6 (jammed at reduced pressure 1e6, not 1e12).
The scenarios share the OLD runs and the NEW seeds: they are compared on the same replicates. Per verdict and
scenario, the replicates that fail and the Wilson 95 % interval of that fraction go to TSV (written atomically);
one line per replicate goes to DIR/replicates.tsv. Finished runs in DIR are reused. Exit status: 0 written,
2 a usage or run error.
"""
import argparse
import math
import os
import shlex
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import ls_equivalence as eq  # noqa: E402

SEEDS = 20
GROWTH_RATES = ("500", "0.05", "0.001")
# scenario: options appended to BIN's `generate` for NEW (none: BIN itself)
SCENARIOS = {"null": (), "epc21": ("--events-per-cycle", "21"), "maxp1e6": ("--max-pressure", "1e6")}
Z95 = 1.959963984540054  # the standard normal's 97.5 % quantile
COLUMNS = ("verdict", "scenario", "replicates", "failed", "fraction", "wilson_lo", "wilson_hi")


class Parser(argparse.ArgumentParser):
    def error(self, message):
        sys.stderr.write(f"ls_equivalence_calibrate: {message}\n")
        sys.exit(2)


def wilson(failed, n, z=Z95):
    """Wilson's score interval for a binomial fraction: sound at 0 or n successes, where the Wald one is empty."""
    p, z2 = failed / n, z * z
    centre = (p + z2 / (2 * n)) / (1 + z2 / n)
    half = z / (1 + z2 / n) * math.sqrt(p * (1 - p) / n + z2 / (4 * n * n))
    return max(0.0, centre - half), min(1.0, centre + half)


def block_seeds(block):
    return range(block * SEEDS + 1, (block + 1) * SEEDS + 1)


def write_wrapper(workdir, name, binary, options):
    """BIN with the options appended to `generate`; the analyses pass through to BIN unchanged."""
    path = os.path.join(workdir, f"granpack-{name}")
    quoted = shlex.quote(binary)
    eq.write_atomic(path, f"#!/bin/bash\n# {name}: BIN with {' '.join(options)} on generate "
                          "(ls_equivalence_calibrate.py)\n"
                          f'if [ "$1" = generate ]; then exec {quoted} "$@" {" ".join(options)}; fi\n'
                          f'exec {quoted} "$@"\n')
    os.chmod(path, 0o755)
    return path


def generators(args):
    """Scenario name -> generator path: BIN for the null, a wrapper for each alternative."""
    return {name: write_wrapper(args.workdir, name, args.bin, opts) if opts else args.bin
            for name, opts in SCENARIOS.items()}


def make_jobs(args, gens):
    """BIN on every block (the null's NEW is BIN on the odd blocks); each alternative on the odd blocks only.
    A record is stamped with the generator file's and BIN's sha256, so a changed wrapper or BIN is rerun."""
    bin_sha = eq.sha256_file(args.bin)
    stamps = {name: (eq.sha256_file(path), bin_sha) for name, path in gens.items()}
    wanted = [("null", block) for block in range(2 * args.replicates)]
    wanted += [(name, 2 * r + 1) for name in SCENARIOS if name != "null" for r in range(args.replicates)]
    return [eq.Job(name, gens[name], args.bin, stamps[name], args.n, g, seed,
                   os.path.join(args.workdir, "runs", name, f"G{g}", f"seed{seed:05d}"))
            for g in sorted(GROWTH_RATES, key=float)  # slowest first: the pool stays full to the end
            for name, block in wanted for seed in block_seeds(block)]


def replicate_rows(records, scenario, r):
    """ls_equivalence's rows, Holm marked, of replicate r: BIN on block 2r as old, the scenario on 2r + 1 as new."""
    view = {}
    for g in GROWTH_RATES:
        for s, (a, b) in enumerate(zip(block_seeds(2 * r), block_seeds(2 * r + 1)), start=1):
            view[("old", g, s)] = records[("null", g, a)]
            view[("new", g, s)] = records[(scenario, g, b)]
    return eq.mark_holm([row for g in GROWTH_RATES for row in eq.rows_for(g, view, range(1, SEEDS + 1))])


def outcomes(records, replicates):
    """One dict per (scenario, replicate): rows, and each verdict's failing rows."""
    out = []
    for scenario in SCENARIOS:
        for r in range(replicates):
            rows = replicate_rows(records, scenario, r)
            out.append({"scenario": scenario, "replicate": r, "rows": len(rows), "failing": eq.verdicts(rows),
                        "min_z_p": min(x["z_p"] for x in rows), "min_ks_p": min(x["ks_p"] for x in rows)})
    return out


def replicates_tsv(results):
    head = ("scenario", "replicate", "rows", *(f"{v}_failing" for v in eq.VERDICTS), "min_z_p", "min_ks_p")
    lines = ["\t".join(head)]
    for o in results:
        failing = [",".join(o["failing"][v]) or "-" for v in eq.VERDICTS]
        lines.append("\t".join([o["scenario"], str(o["replicate"]), str(o["rows"]), *failing,
                                f"{o['min_z_p']:.3g}", f"{o['min_ks_p']:.3g}"]))
    return "\n".join(lines) + "\n"


def table(args, results, bin_sha):
    rows_seen = sorted({o["rows"] for o in results})
    head = [
        "Calibration of the verdicts of tests/generate/ls_equivalence.py "
        "(tests/generate/ls_equivalence_calibrate.py)",
        f"design: {args.replicates} replicates per scenario; replicate r: OLD = BIN on seeds {SEEDS} (2r) + 1 .. "
        f"{SEEDS} (2r + 1), NEW on seeds {SEEDS} (2r + 1) + 1 .. {SEEDS} (2r + 2) (disjoint blocks); N = {args.n}; "
        f"{SEEDS} seeds per side; G = {', '.join(GROWTH_RATES)}; voronoi and cna (cutoff {eq.CUTOFF}) by BIN for "
        "both sides",
        "scenarios: null (NEW = BIN: failures are false alarms), epc21 (NEW = BIN --events-per-cycle 21), "
        "maxp1e6 (NEW = BIN --max-pressure 1e6); they share the OLD runs and the NEW seeds",
        f"verdicts: family_wise_holm (Holm-Bonferroni, family-wise alpha {eq.ALPHA:g}, z_p and ks_p of every row), "
        f"literal_rule (every row |z| < {eq.Z_LIMIT:g} and KS p > {eq.P_LIMIT:g}); rows per replicate "
        f"{rows_seen[0]}..{rows_seen[-1]}",
        "failed = replicates whose verdict is FAIL; fraction = failed / replicates; wilson_lo, wilson_hi = the "
        "Wilson 95 % score interval of the fraction",
        f"BIN sha256 {bin_sha}",
    ]
    lines = ["".join(f"# {h}\n" for h in head), "\t".join(COLUMNS) + "\n"]
    for verdict in eq.VERDICTS:
        for scenario in SCENARIOS:
            failed = sum(bool(o["failing"][verdict]) for o in results if o["scenario"] == scenario)
            lo, hi = wilson(failed, args.replicates)
            lines.append(f"{verdict}\t{scenario}\t{args.replicates}\t{failed}\t{failed / args.replicates:.4f}\t"
                         f"{lo:.4f}\t{hi:.4f}\n")
    return "".join(lines)


def parse_args(argv):
    ap = Parser(description=__doc__.splitlines()[0])
    ap.add_argument("--bin", required=True, help="the granpack binary (OLD, and NEW of every scenario)")
    ap.add_argument("--workdir", required=True, help="runs, wrappers and replicates.tsv; reused on a rerun")
    ap.add_argument("--out", required=True, help="the calibration table (TSV, written atomically)")
    ap.add_argument("--replicates", type=int, default=40, help="replicates per scenario (default 40)")
    ap.add_argument("--n", type=int, default=300, help="spheres per packing (default 300)")
    ap.add_argument("--jobs", type=int, default=2, help="runs at a time (default 2)")
    args = ap.parse_args(argv)
    if args.replicates < 1 or args.n < 2 or args.jobs < 1:
        ap.error("--replicates and --jobs must be at least 1, --n at least 2")
    args.bin = os.path.abspath(args.bin)
    if not (os.path.isfile(args.bin) and os.access(args.bin, os.X_OK)):
        ap.error(f"--bin: not an executable file: {args.bin}")
    if not os.path.isdir(os.path.dirname(os.path.abspath(args.out))):
        ap.error(f"--out: no such directory for {args.out}")
    args.workdir = os.path.abspath(args.workdir)
    return args


def main(argv=None):
    args = parse_args(sys.argv[1:] if argv is None else argv)
    start = time.monotonic()
    try:
        os.makedirs(args.workdir, exist_ok=True)
        records, reused = eq.run_all(make_jobs(args, generators(args)), args.jobs)
        results = outcomes(records, args.replicates)
        eq.write_atomic(os.path.join(args.workdir, "replicates.tsv"), replicates_tsv(results))
        text = table(args, results, eq.sha256_file(args.bin))
        eq.write_atomic(args.out, text)
    except (eq.RunError, OSError) as e:
        sys.stderr.write(f"ls_equivalence_calibrate: {e}\n")
        return 2
    except KeyError as e:
        sys.stderr.write(f"ls_equivalence_calibrate: a granpack JSON lacks the key {e}\n")
        return 2
    sys.stdout.write(text)
    print(f"ls_equivalence_calibrate: {len(records) - reused} runs made, {reused} reused, "
          f"{time.monotonic() - start:.0f} s wall; {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
