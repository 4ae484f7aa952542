#!/bin/bash
# A clone in a folder with nothing beside it: builds, passes the fast tests, and runs the smoke profile with
# the Finney rows present (imported, not "missing"). Slow: a whole build and the smoke profile (~10 min).
source "$(dirname "$0")/../lib.bash"
[ -d "$SRC/.git" ] || { echo "standalone_clone: $SRC is not a git clone" >&2; exit 1; }
mkdir lonely && git clone -q "$SRC" lonely/repo || { echo "clone failed" >&2; exit 1; }
[ "$(ls -A lonely)" = repo ] || fail "the clone's folder holds more than the clone"
cd lonely/repo
expect_ok "make test in the lonely clone" make test JOBS=2
expect_ok "smoke tables in the lonely clone" snakemake --profile workflow/profiles/local --cores 2 \
  results/tables/points.tsv --config profile=smoke
# Columns by their header names (the table's columns have moved before): the Finney point's status is "ok".
awk -F'\t' '/^#/ {next} !h {for (k = 1; k <= NF; k++) c[$k] = k; h = 1; next}
  $c["point"] == "finney1970" && $c["status"] == "ok" {ok = 1} END {exit !ok}' results/tables/points.tsv \
  || fail "no imported Finney row in points.tsv: $(grep finney1970 results/tables/points.tsv | head -c 300)"
grep -q 'missing' <(grep finney1970 results/tables/points.tsv) && fail "a Finney row is missing"
finish
