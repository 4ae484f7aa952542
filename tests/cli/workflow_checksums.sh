#!/bin/bash
# The workflow's checksummed intermediates, on a private copy of the workflow (so the repository's results/
# is untouched), with the real granpack:
#  - every job seals what it made; verify.sh rehashes all and passes;
#  - one flipped byte in a packing is caught by verify.sh (naming that file, and only it) and by the next
#    job that consumes the packing, which refuses to run and leaves no output.
source "$(dirname "$0")/lib.bash"
SMK=(snakemake --profile workflow/profiles/local --cores 2)
mkdir -p repo/build/bin
cp -r "$SRC/workflow" "$SRC/figures" "$SRC/paper" "$SRC/data" "$SRC/CMakeLists.txt" repo/
mkdir -p repo/src
cp "$GRANPACK" repo/build/bin/granpack   # after the sources: newer, so the workflow does not rebuild it
cd repo
rm -rf results .snakemake

# 1. Two real jobs (an experiment's import, Poisson points), then verify.
expect_ok "snakemake makes two packings" "${SMK[@]}" results/packings/exp/finney1970.h5 results/packings/poisson/n1000/r1.h5
for f in results/sha256/packings/exp/finney1970.sha256 results/sha256/packings/poisson/n1000/r1.sha256; do
  [ -s "$f" ] || fail "no sidecar $f"
done
grep -q "  results/packings/poisson/n1000/r1.h5$" results/sha256/packings/poisson/n1000/r1.sha256 \
  || fail "sidecar does not name the packing by its repository-relative path"
expect_ok "verify passes on untouched files" workflow/scripts/verify.sh --sidecars
cat results/sha256/packings/*/*.sha256 results/sha256/packings/poisson/*/*.sha256 2>/dev/null | sort -u -k2 \
  > results/MANIFEST.sha256
expect_ok "verify passes on the manifest" workflow/scripts/verify.sh

# 2. Flip one byte in the middle of the Poisson packing.
target=results/packings/poisson/n1000/r1.h5
size=$(stat -c %s "$target")
/usr/bin/python3 - "$target" $((size / 2)) <<'PY'
import sys
path, at = sys.argv[1], int(sys.argv[2])
with open(path, "r+b") as f:
    f.seek(at); b = f.read(1); f.seek(at); f.write(bytes([b[0] ^ 0x01]))
PY
workflow/scripts/verify.sh > out.txt 2> err.txt && fail "verify passed after a flipped byte"
grep -q "checksum: $target: MISMATCH" err.txt || fail "verify did not name the flipped file: $(cat err.txt)"
[ "$(grep -c MISMATCH err.txt)" -eq 1 ] || fail "verify named more than the one changed file: $(cat err.txt)"
echo "ok: verify names the flipped byte -> $(grep MISMATCH err.txt)"
"${SMK[@]}" results/analysis/poisson/n1000/r1.voronoi.json > out.txt 2>&1 && fail "a job consumed a corrupted packing"
grep -rq "MISMATCH" results/logs/voronoi/poisson/n1000/r1.log \
  || fail "the consuming job did not report the mismatch: $(tail -3 results/logs/voronoi/poisson/n1000/r1.log)"
[ ! -e results/analysis/poisson/n1000/r1.voronoi.json ] || fail "the consuming job left an output"
echo "ok: the consuming job refuses the corrupted packing"

finish
