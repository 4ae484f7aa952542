# The bad-input corpus (tests/cli/bad_input/cases.tsv): each case's exit status and message, one line on
# stderr starting "granpack" when it fails, no control byte in it, the sentinel output untouched with nothing
# beside it, and no input changed or file added. A case that hangs fails after 60 s.
source "$(dirname "$0")/lib.bash"
CORPUS=$SRC/tests/cli/bad_input
mkdir run && cd run  # the checker's own files stay in .., out of the snapshot

cp "$CORPUS"/text/* .
/usr/bin/python3 "$CORPUS/make_hdf5.py" . || { fail "make_hdf5.py (python3-h5py installed?)"; finish; }
"$GRANPACK" import good.txt --periodic 5 --out good.h5 || fail "setup: good.h5"
for i in 0 1 2; do for j in 0 1 2; do for k in 0 1 2; do echo "$i.1 $j.1 $k.1"; done; done; done > lattice.txt
"$GRANPACK" import lattice.txt --bounded --out bounded.h5 || fail "setup: bounded.h5"
# 512 grains, 64 of them 2 d inside the hull: a cutoff of 30 d reaches them all, but the run is short.
for i in 0 1 2 3 4 5 6 7; do for j in 0 1 2 3 4 5 6 7; do for k in 0 1 2 3 4 5 6 7; do echo "$i $j $k"; done; done; done > l8.txt
"$GRANPACK" import l8.txt --bounded --out dense.h5 || fail "setup: dense.h5"
ln -s good.h5 link.h5
ln good.h5 hard.h5
mkfifo fifo
mkdir dir sentinel
printf 'sentinel\n' > sentinel/out
# Every name with its type, size, inode and modification time, but in dir/ (where the cases that succeed write).
snapshot() { find . -path ./dir -prune -o -printf '%p %y %s %i %T@\n' | sort; }
snapshot > ../before.txt

cases=0
while IFS=$'\t' read -r want pattern words; do
  [[ -z $want || $want == \#* ]] && continue
  cases=$((cases + 1))
  eval "args=($words)"
  for k in "${!args[@]}"; do [ "${args[$k]}" = OUT ] && args[$k]=sentinel/out; done
  t0=$(date +%s%N)
  timeout "${CORPUS_TIMEOUT:-60}" "$GRANPACK" "${args[@]}" > ../stdout.case 2> ../stderr.case < /dev/null
  rc=$?
  [ -z "${CORPUS_TIMES:-}" ] || echo "$(( ($(date +%s%N) - t0) / 1000000 )) ms: $words"
  name="[$words]"
  [ $rc -eq "$want" ] || fail "$name: exit $rc, expected $want: $(head -c 300 ../stderr.case)"
  if [ "$want" -ne 0 ]; then
    [ "$(wc -l < ../stderr.case)" -eq 1 ] || fail "$name: $(wc -l < ../stderr.case) stderr lines: $(head -c 300 ../stderr.case)"
    grep -q '^granpack' ../stderr.case || fail "$name: not granpack's message: $(head -c 200 ../stderr.case)"
    grep -Eq -- "$pattern" ../stderr.case || fail "$name: message does not match /$pattern/: $(head -c 300 ../stderr.case)"
  else
    cat ../stdout.case ../stderr.case | grep -Eq -- "$pattern" || fail "$name: output does not match /$pattern/: $(head -c 300 ../stdout.case ../stderr.case)"
  fi
  LC_ALL=C grep -q $'[\x01-\x09\x0b-\x1f\x7f]' ../stderr.case && fail "$name: a control byte reached stderr"
  [ "$(cat sentinel/out)" = sentinel ] || fail "$name: the sentinel output was changed"
  [ "$(ls -A sentinel)" = out ] || fail "$name: left beside the sentinel: $(ls -A sentinel | tr '\n' ' ')"
  snapshot > ../after.txt
  cmp -s ../before.txt ../after.txt || { fail "$name: inputs changed or files added: $(diff ../before.txt ../after.txt | head -5)"; snapshot > ../before.txt; }
  rm -f ../after.txt
done < "$CORPUS/cases.tsv"
[ $cases -ge 60 ] || fail "only $cases cases read"
echo "$cases cases"
finish
