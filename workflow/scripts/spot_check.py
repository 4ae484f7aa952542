#!/usr/bin/python3
"""make spot-check: audit a finished run without redoing it. Every packing is byte-reproducible from its
identity, so a seeded sample of the run's manifest (every job kind at least once: the cheapest identity of
each kind, the rest drawn at random among the cheap; or named items) is regenerated with its analyses from nothing in a
scratch folder and hashed against the manifest; then the run's tables are recomputed from the run's own
analyses and hashed the same way. One line per item, then a verdict; exit 1 on any mismatch (named), 2 when
the run cannot be judged (made by other code, or no manifest).
usage: spot_check.py [--run RESULTS] [--n N] [--seed S] [--item STEM]... [--profile P] [--jobs J] [--keep]"""
import argparse
import os
import random
import re
import shutil
import subprocess
import sys
import tempfile
from collections import defaultdict

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import compare_manifest  # noqa: E402
import wf  # noqa: E402

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
# What makes a run's bytes: a run made where any of these differ is not judged.
CODE_PATHS = ["src", "CMakeLists.txt", "data", "figures", "workflow"]
# Parts of those that only size or check jobs (limits, profiles, references, this audit): never a byte.
NOT_OUTPUTS = ["workflow/profiles", "workflow/reference", "workflow/envs", "workflow/config/cost_model.yaml",
               "workflow/scripts/cost_model.py", "workflow/scripts/spot_check.py"]
_FILE = re.compile(r"^(?:results/(?P<area>packings|analysis|stability)/)(?P<stem>.+?)"
                   r"(?:\.(?:volumes|voronoi_status|voronoi|cna|info_status|info|status|voropp))?"
                   r"\.(?:h5|json|txt|side)$")


def say(line):
    print(line, flush=True)


def refuse(why):
    print(f"spot-check: cannot judge this run: {why}", file=sys.stderr)
    sys.exit(2)


def git(*args, cwd=REPO):
    r = subprocess.run(["git", *args], cwd=cwd, capture_output=True, text=True)
    return r.stdout.strip() if r.returncode == 0 else None


def run_record(run, root):
    """(commit, profile) that made the run: results/RUN.tsv, or for runs made before it existed the commit
    of the checkout holding the run (said so)."""
    path = os.path.join(run, "RUN.tsv")
    if os.path.isfile(path):
        with open(path, encoding="utf-8") as f:
            rec = dict(line.rstrip("\n").split("\t", 1) for line in f if "\t" in line)
        return rec.get("commit", ""), rec.get("profile"), rec.get("tree", "")
    commit = git("rev-parse", "HEAD", cwd=root)
    if not commit:
        refuse(f"{path} is missing and {root} is not a git checkout: no record of the code that made it")
    say(f"spot-check: {path} missing (a run from before runs recorded their commit): "
        f"taking the commit of the checkout holding it, {commit[:12]}")
    return commit, None, ""


def check_code(commit, tree):
    if not commit or commit == "unknown":
        refuse("the run records no commit")
    if tree == "modified":
        refuse(f"the run was made by commit {commit[:12]} with uncommitted changes to its code")
    if git("cat-file", "-e", f"{commit}^{{commit}}") is None:
        refuse(f"the run was made by commit {commit[:12]}, unknown to this repository")
    spec = CODE_PATHS + [f":(exclude){p}" for p in NOT_OUTPUTS]
    changed = git("diff", "--name-only", commit, "--", *spec)
    untracked = git("ls-files", "--others", "--exclude-standard", "--", *spec)
    files = sorted(set((changed or "").split() + (untracked or "").split()))
    if changed is None:
        refuse(f"git diff against {commit[:12]} failed")
    if files:
        head = git("rev-parse", "--short=12", "HEAD")
        refuse(f"the run was made by commit {commit[:12]}, this code ({head}, with its working tree) differs "
               f"in {len(files)} file(s): {', '.join(files[:8])}{' ...' if len(files) > 8 else ''}")


def read_manifest(root):
    path = os.path.join(root, "results", "MANIFEST.sha256")
    if not os.path.isfile(path):
        refuse(f"no {path}")
    return compare_manifest.read_manifest(path)


def items_of(manifest):
    """{item: [files]} and {item: kind}: a packing with its analyses, or a stability identity."""
    files, kinds = defaultdict(list), {}
    for name in sorted(manifest):
        m = _FILE.match(name)
        if not m:
            continue
        stem, area = m["stem"], m["area"]
        key = f"stability/{stem}" if area == "stability" and not stem.startswith("fcc/") else stem
        files[key].append(name)
        first = stem.split("/")[0]
        if key.startswith("stability/"):
            kinds[key] = f"stability {first}"
        else:
            kinds[key] = "jt annealed" if first == "jt" and "/f" in stem else first
    return files, kinds


def sidecar_index(run, root):
    """{file: the sidecar that seals it} over the run's sidecars: the sidecar is always a declared output of
    the job that made the file (some files, like FCC Voronoi volumes, are not), so it is what to ask for."""
    index = {}
    for d, _, names in os.walk(os.path.join(run, "sha256")):
        for n in names:
            if n.endswith(".sha256"):
                p = os.path.join(d, n)
                with open(p, encoding="utf-8") as f:
                    for line in f:
                        index[line.rstrip("\n").partition("  ")[2]] = os.path.relpath(p, root)
    return index


def cpu_by_item(run, items):
    """CPU seconds (user + sys) the run recorded per item (results/timing/rusage/), and the run's total."""
    cost, total = defaultdict(float), 0.0
    base = os.path.join(run, "timing", "rusage")
    for d, _, names in os.walk(base):
        for n in names:
            if not n.endswith(".tsv"):
                continue
            p = os.path.join(d, n)
            with open(p, encoding="utf-8") as f:
                lines = f.read().split("\n")
            try:
                _, user, system, _ = lines[1].split("\t")
                s = float(user) + float(system)
            except (IndexError, ValueError):
                continue
            total += s
            # generate: <stem>; stability LS/JT: stability/<stem> (the item's own name); analyses:
            # voronoi/<stem>, cna/<stem>; FCC: stability/fcc/<stem>.voronoi|.voropp (item fcc/<stem>).
            rel = re.sub(r"\.(voronoi|voropp)$", "", os.path.relpath(p, base)[:-4])
            for key in (rel, rel.split("/", 1)[-1]):
                if key in items:
                    cost[key] += s
                    break
    return cost, total


def sample(files, kinds, cost, n, seed, named):
    if named:
        unknown = [s for s in named if s not in files]
        if unknown:
            refuse(f"not in the run's manifest: {', '.join(unknown)}")
        return list(named)
    by_kind = defaultdict(list)
    for item in sorted(files):
        by_kind[kinds[item]].append(item)
    chosen = [min(v, key=lambda i: (cost.get(i, 0.0), i)) for _, v in sorted(by_kind.items())]
    # The random rest only among items no costlier than the dearest pick so far (or 60 s), so that the
    # default size stays minutes whatever the profile (a paper LS packing at G = 1e-5 takes hours).
    budget = max([60.0] + [cost.get(i, 0.0) for i in chosen])
    rest = [i for i in sorted(files) if i not in chosen and cost.get(i, 0.0) <= budget]
    chosen += random.Random(seed).sample(rest, max(0, min(n - len(chosen), len(rest))))
    return chosen


def copy_code(dest, old=None):
    """The repository's tracked files (as in the working tree) and the built granpack into dest."""
    listed = subprocess.run(["git", "ls-files", "-z"], cwd=REPO, capture_output=True, check=True).stdout
    for rel in filter(None, listed.decode().split("\0")):
        src = os.path.join(REPO, rel)
        if not os.path.isfile(src):
            continue
        os.makedirs(os.path.join(dest, os.path.dirname(rel)), exist_ok=True)
        shutil.copy2(src, os.path.join(dest, rel))
        if old is not None:
            os.utime(os.path.join(dest, rel), (old, old))
    binary = os.path.join(REPO, "build", "bin", "granpack")
    if not os.access(binary, os.X_OK):
        refuse(f"no {binary}: make build first")
    os.makedirs(os.path.join(dest, "build", "bin"))
    shutil.copy2(binary, os.path.join(dest, "build", "bin", "granpack"))
    os.utime(os.path.join(dest, "build", "bin", "granpack"), None if old is None else (old + 1, old + 1))


def snakemake(where, profile, jobs, targets, log, extra=()):
    cmd = ["/usr/bin/python3", "-m", "snakemake", "--cores", str(jobs), "--config", f"profile={profile}",
           *extra, "--", *targets]
    with open(log, "w", encoding="utf-8") as f:
        return subprocess.run(cmd, cwd=where, stdout=f, stderr=subprocess.STDOUT).returncode


def link_tree(src, dest, skip):
    """Hard links (copies across file systems) of src's files into dest, mtimes kept, but those in skip."""
    for d, _, names in os.walk(src):
        for n in names:
            p = os.path.join(d, n)
            rel = os.path.relpath(p, src)
            if rel in skip:
                continue
            q = os.path.join(dest, rel)
            os.makedirs(os.path.dirname(q), exist_ok=True)
            try:
                os.link(p, q)
            except OSError:
                shutil.copy2(p, q)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--run", default="results", help="the run's results folder")
    ap.add_argument("--n", type=int, default=10, help="items to sample (at least one per job kind)")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--item", action="append", default=[], help="an item to check instead of sampling")
    ap.add_argument("--profile", help="the run's profile (default: the one it recorded)")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--keep", action="store_true", help="keep the scratch folder")
    a = ap.parse_args()
    run = os.path.abspath(a.run)
    root = os.path.dirname(run)
    manifest = read_manifest(root)
    commit, profile, tree = run_record(run, root)
    profile = a.profile or profile
    if not profile:
        refuse("the run records no profile: name it (PROFILE=...)")
    check_code(commit, tree)
    files, kinds = items_of(manifest)
    cost, total = cpu_by_item(run, files)
    chosen = sample(files, kinds, cost, a.n, a.seed, a.item)
    say(f"spot-check: run {run} (profile {profile}, commit {commit[:12]}): {len(files)} items of "
        f"{len(set(kinds.values()))} kinds; checking {len(chosen)}")
    scratch = tempfile.mkdtemp(prefix="granpack-spot-check.")
    bad = []
    try:
        regen = os.path.join(scratch, "regenerate")
        copy_code(regen)
        index = sidecar_index(run, root)
        targets = sorted({index.get(f, f) for i in chosen for f in files[i]})
        rc = snakemake(regen, profile, a.jobs, targets, os.path.join(scratch, "regenerate.log"))
        for i in chosen:
            wrong = [f for f in files[i] if not os.path.isfile(os.path.join(regen, f))
                     or wf.sha256_file(os.path.join(regen, f)) != manifest[f]]
            if wrong:
                bad.append(i)
            say(f"{'MISMATCH' if wrong else 'ok':8s} {kinds[i]:16s} {i}: {len(files[i])} files"
                + (f", differ: {', '.join(os.path.basename(w) for w in wrong)}" if wrong else "")
                + f" ({cost.get(i, 0.0):.2f} s CPU in the run)")
        if rc != 0:
            bad.append("regeneration")
            say(f"MISMATCH regeneration failed (snakemake status {rc}; {os.path.join(scratch, 'regenerate.log')})")
        tables = sorted(f for f in manifest if f.startswith(("results/tables/", "figures/", "results/paper/")))
        redo = os.path.join(scratch, "tables")
        oldest = min(os.path.getmtime(os.path.join(root, f)) for f in manifest) - 1000
        copy_code(redo, old=oldest)
        made = {index.get(t, t) for t in tables}
        link_tree(run, os.path.join(redo, "results"),
                  {os.path.relpath(t, "results") for t in set(tables) | made if t.startswith("results/")})
        rc = snakemake(redo, profile, a.jobs, sorted(made), os.path.join(scratch, "tables.log"),
                       ["--allowed-rules", "aggregate_static", "aggregate_global", "aggregate_volumes",
                        "aggregate_stability", "precision", "paper_numbers", "claims_calibration"])
        for t in tables:
            p = os.path.join(redo, t)
            ok = os.path.isfile(p) and wf.sha256_file(p) == manifest[t]
            if not ok:
                bad.append(t)
            say(f"{'ok' if ok else 'MISMATCH':8s} {'table':16s} {t}: recomputed from the run's analyses")
        if rc != 0:
            bad.append("tables")
            say(f"MISMATCH tables: snakemake status {rc} ({os.path.join(scratch, 'tables.log')})")
    finally:
        if a.keep or bad:
            say(f"spot-check: scratch folder kept: {scratch}")
        else:
            shutil.rmtree(scratch, ignore_errors=True)
    covered = sum(cost.get(i, 0.0) for i in chosen)
    share = f"{100 * covered / total:.2f}% of the run's {total:.0f} s CPU" if total > 0 else "the run has no timings"
    if bad:
        say(f"spot-check: FAIL: {len(bad)} mismatch(es): {', '.join(bad)} (sample: {share})")
        sys.exit(1)
    say(f"spot-check: PASS: {len(chosen)} items ({sum(len(files[i]) for i in chosen)} files) and {len(tables)} "
        f"tables match the manifest; the sample is {covered:.1f} s, {share}")


if __name__ == "__main__":
    main()
