#!/bin/bash
# make spot-check on a smoke run, in a clean clone of the repository's HEAD (slow: a build and the smoke
# profile, ~5 min on 2 cores):
#  - the untouched run passes, every job kind sampled, the tables recomputed;
#  - a planted mismatch: one packing altered and its sidecar and the manifest rewritten to match, so that
#    make verify passes; spot-check with that packing in its sample fails and names it;
#  - a run made by other code (a commit that changes src/) is refused, naming the commit.
source "$(dirname "$0")/../lib.bash"
export TMPDIR=$WORK   # spot-check keeps its scratch folder after a mismatch: inside this test's folder
git -C "$SRC" rev-parse --git-dir > /dev/null 2>&1 || { echo "spot_check: $SRC is not a git repository" >&2; exit 1; }
git clone -q "$SRC" repo || { echo "clone failed" >&2; exit 1; }
cd repo
git config user.email test@granpack.invalid && git config user.name test
mkdir -p build/bin && cp "$GRANPACK" build/bin/granpack   # newer than the sources: not rebuilt
expect_ok "the smoke run" snakemake --profile workflow/profiles/local --cores 2 figures --config profile=smoke
grep -qx "profile	smoke" results/RUN.tsv || fail "results/RUN.tsv does not record the profile"
grep -qx "commit	$(git rev-parse HEAD)" results/RUN.tsv || fail "results/RUN.tsv does not record HEAD"

start=$(date +%s)
/usr/bin/python3 workflow/scripts/spot_check.py --n 12 --seed 3 > pass.txt 2>&1 \
  || fail "spot-check fails on an untouched run: $(grep -v '^ok' pass.txt | head -n 20)"
echo "spot-check of the smoke run: $(( $(date +%s) - start )) s wall"
grep -q "^spot-check: PASS" pass.txt || fail "no PASS verdict: $(tail -n 2 pass.txt)"
for kind in ls lsa jt poisson exp fcc "stability ls" "stability jt"; do
  grep -q "^ok  *$kind  " pass.txt || fail "job kind '$kind' not sampled"
done
grep -q "^ok  *table  *results/tables/points.tsv" pass.txt || fail "points.tsv not recomputed"
echo "ok: spot-check passes: $(tail -n 1 pass.txt)"

# Plant: one packing's bytes changed (the last digit of its packing fraction, still valid JSON), its sidecar
# and the manifest rewritten to match.
victim=results/packings/ls/n250/g0.05/r2
/usr/bin/python3 - "$victim.json" <<'PY'
import re, sys
text = open(sys.argv[1]).read()
m = re.search(r'"packing_fraction": [0-9.]*([0-9])', text)
open(sys.argv[1], "w").write(text[:m.start(1)] + str((int(m.group(1)) + 1) % 10) + text[m.end(1):])
PY
/usr/bin/python3 -m json.tool "$victim.json" > /dev/null || fail "the planted JSON is not valid"
sidecar=results/sha256/packings/ls/n250/g0.05/r2.sha256
new=$(sha256sum "$victim.json" | cut -d' ' -f1)
sed -i "s|^[0-9a-f]*  $victim.json\$|$new  $victim.json|" "$sidecar" results/MANIFEST.sha256
expect_ok "make verify passes on the planted run" workflow/scripts/verify.sh
/usr/bin/python3 workflow/scripts/spot_check.py --item ls/n250/g0.05/r2 --item ls/n250/g500/r1 > plant.txt 2>&1
[ $? -eq 1 ] || fail "spot-check did not fail on the planted packing: $(tail -n 3 plant.txt)"
grep -q "^MISMATCH .* ls/n250/g0.05/r2: .*differ: r2.json" plant.txt || fail "the mismatch is not named: $(cat plant.txt)"
grep -q "^ok .* ls/n250/g500/r1:" plant.txt || fail "the untouched packing is not ok: $(cat plant.txt)"
grep -q "^spot-check: FAIL: .*ls/n250/g0.05/r2" plant.txt || fail "the verdict does not name it: $(tail -n 1 plant.txt)"
echo "ok: the planted packing is caught: $(grep MISMATCH plant.txt)"

# Other code: a commit that changes what makes the outputs.
made=$(git rev-parse --short=12 HEAD)
echo "// changed" >> src/cli/main.cpp && git commit -qam "change the code"
/usr/bin/python3 workflow/scripts/spot_check.py > other.txt 2>&1
[ $? -eq 2 ] || fail "spot-check judged a run made by other code"
grep -q "made by commit $made.*src/cli/main.cpp" other.txt || fail "the refusal does not say which: $(cat other.txt)"
echo "ok: refused: $(cat other.txt)"
finish
