"""results/MANIFEST.sha256: every intermediate this run made (packings, analyses, tables), one sha256sum
line each with its repository-relative path, sorted by path; the union of the jobs' sidecars, each file
rehashed against its sidecar first (a file changed since it was made stops the manifest, by name).
Timings (results/timing/) and drawings (PDF, PNG) are not in it: they differ between identical runs.
Beside it, outside it, results/RUN.tsv: the commit and profile that made the run (make spot-check judges
only runs of its own code)."""
import os
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import wf  # noqa: E402
from spot_check import CODE_PATHS, NOT_OUTPUTS  # noqa: E402


def run_record(profile):
    """commit, tree (clean or modified: uncommitted changes to what makes the outputs) and profile."""
    def git(*args):
        r = subprocess.run(["git", *args], capture_output=True, text=True)
        return r.stdout.strip() if r.returncode == 0 else None

    commit = git("rev-parse", "HEAD") or "unknown"
    status = git("status", "--porcelain", "--", *CODE_PATHS, *[f":(exclude){p}" for p in NOT_OUTPUTS])
    tree = "unknown" if status is None else "modified" if status else "clean"
    return f"commit\t{commit}\ntree\t{tree}\nprofile\t{profile}\n"


def main(sm):
    wf.check(sm.input)
    lines = {}
    for s in sm.input:
        with open(s, encoding="utf-8") as f:
            for line in f:
                digest, _, path = line.rstrip("\n").partition("  ")
                if path in lines and lines[path] != digest:
                    wf.fail(f"{path}: two sidecars disagree")
                lines[path] = digest
    wf.write_text(sm.output[0], "".join(f"{lines[p]}  {p}\n" for p in sorted(lines)))
    wf.write_text(sm.output.run, run_record(sm.params.profile))
    print(f"manifest: {len(lines)} files from {len(sm.input)} sidecars", file=sys.stderr)


if __name__ == "__main__":
    main(wf.snakemake_args())
