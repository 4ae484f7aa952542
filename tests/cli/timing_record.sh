#!/bin/bash
# granpack --json --timing FILE: the keys that differ between identical runs (clock times and rates) go to
# FILE, the rest to stdout, for every command the workflow stores the JSON of. Checked per command: stdout
# with --timing is the same bytes in two identical runs and holds no such key; the two parts together are
# the keys of the plain --json object, in its order; the record is written atomically and never over an
# input or the --out file; --timing without --json is refused before any work.
source "$(dirname "$0")/lib.bash"
G=$GRANPACK

# keys.py PLAIN SPLIT TIMING: the split is exact (same keys, same order, same values where stored).
cat > keys.py <<'PY'
import json, sys
load = lambda p: json.load(open(p), object_pairs_hook=list, parse_float=str, parse_int=str)
plain, split, timing = (load(p) for p in sys.argv[1:4])
timed = lambda k: k.endswith("_seconds") or k.endswith("_per_second")
assert [k for k, _ in split] == [k for k, _ in plain if not timed(k)], "stored keys"
assert [k for k, _ in timing] == [k for k, _ in plain if timed(k)], "timing keys"
assert timing, "no timing key at all"
stable = {k: v for k, v in plain if not timed(k) and k not in ("wall_seconds",)}
assert all(stable[k] == v for k, v in split), "a stored value changed"
PY

run_case() {  # NAME CMD... (the command without --json/--timing; it writes its --out itself if any)
  local name=$1; shift
  rm -f a.h5 b.h5 plain.h5 t1.json t2.json
  "$@" --json > plain.json 2> /dev/null || { fail "$name: plain --json run"; return; }
  rm -f a.h5 b.h5
  "$@" --json --timing t1.json > s1.json 2> /dev/null || { fail "$name: --timing run"; return; }
  rm -f a.h5 b.h5
  "$@" --json --timing t2.json > s2.json 2> /dev/null || { fail "$name: second --timing run"; return; }
  cmp -s s1.json s2.json || fail "$name: stdout with --timing differs between identical runs"
  grep -q -E '_seconds"|_per_second"' s1.json && fail "$name: a timing key left on stdout: $(cat s1.json)"
  /usr/bin/python3 keys.py plain.json s1.json t1.json 2> err.txt || fail "$name: split not exact: $(cat err.txt)"
  ls ./*.tmp.* > /dev/null 2>&1 && fail "$name: a temporary was left"
  echo "ok: $name"
}

"$G" generate poisson --n 500 --seed 3 --out pts.h5 --quiet 2> /dev/null || "$G" generate poisson --n 500 --seed 3 --out pts.h5
"$G" generate ls --n 200 --seed 4 --growth-rate 0.05 --out ls.h5 --quiet
run_case "generate poisson" "$G" generate poisson --n 500 --seed 3 --out a.h5
run_case "generate ls" "$G" generate ls --n 200 --seed 4 --growth-rate 0.05 --out a.h5 --quiet
run_case "generate jt" "$G" generate jt --n 200 --seed 5 --contraction 1e-3 --out a.h5 --quiet
run_case "voronoi" "$G" voronoi ls.h5 --out a.h5
run_case "cna" "$G" cna ls.h5

# Refused before any work, with one line: no --json, the record over the input or over --out, a directory.
expect_error "--timing without --json" a.h5 "$G" generate ls --n 50 --seed 1 --growth-rate 0.05 --out a.h5 --timing t.json
[ ! -e t.json ] || fail "a record was written without --json"
cp ls.h5 in.h5
expect_error "--timing over the input" v.h5 "$G" voronoi in.h5 --out v.h5 --json --timing in.h5
cmp -s in.h5 ls.h5 || fail "the input was changed"
expect_error "--timing over --out" a.h5 "$G" generate poisson --n 50 --seed 1 --out a.h5 --json --timing a.h5
mkdir -p adir
expect_error "--timing onto a directory" a.h5 "$G" generate poisson --n 50 --seed 1 --out a.h5 --json --timing adir
finish
