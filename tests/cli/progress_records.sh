# Progress records when stderr is not a terminal: "progress: <command> elapsed ...", one line each, with an
# estimate; --quiet prints none; neither changes a stored byte; status_json.py skips them.
source "$(dirname "$0")/lib.bash"

ls_run() { "$GRANPACK" generate ls --n 300 --seed 3 --growth-rate 0.05 "$@"; }
ls_run --out a.h5 --progress 0.001 2> ls.err || fail "ls with --progress: $(tail -1 ls.err)"
grep -q '^progress: generate ls elapsed [0-9]*s phi 0\.[0-9]*  Z ' ls.err || fail "no ls progress record: $(head -c 300 ls.err)"
grep -q '^progress: .* eta [0-9]*s$' ls.err || fail "no ls record carries an eta: $(tail -2 ls.err)"
grep -qv '^progress: ' ls.err && fail "ls printed something else: $(grep -v '^progress: ' ls.err | head -2)"
ls_run --out b.h5 --quiet 2> quiet.err || fail "ls --quiet"
[ ! -s quiet.err ] || fail "--quiet printed: $(head -c 200 quiet.err)"
cmp -s a.h5 b.h5 || fail "progress records changed the stored packing"
expect_error "--progress and --quiet" c.h5 "$GRANPACK" generate ls --n 300 --seed 3 --growth-rate 0.05 --quiet --progress 5 --out c.h5
expect_error "--progress 0" c.h5 "$GRANPACK" generate ls --n 300 --seed 3 --growth-rate 0.05 --progress 0 --out c.h5

"$GRANPACK" generate jt --n 500 --seed 2 --contraction 1e-3 --progress 0.001 --out jt.h5 2> jt.err || fail "jt: $(tail -1 jt.err)"
grep -q '^progress: generate jt elapsed [0-9]*s sweep [0-9]* ' jt.err || fail "no jt progress record: $(head -c 300 jt.err)"
grep -q '^progress: generate jt .*(relaxing)' jt.err || grep -q '^progress: generate jt .* eta [0-9]*s$' jt.err \
  || fail "no jt record while contracting carries an eta: $(tail -2 jt.err)"
"$GRANPACK" generate jt --n 500 --seed 2 --contraction 1e-3 --quiet --out jt2.h5 2> jt2.err || fail "jt --quiet"
cmp -s jt.h5 jt2.h5 || fail "progress records changed the stored JT packing"

# A failed job's message is its last line that is not a progress record.
printf 'progress: generate ls elapsed 60s phi 0.5\ngranpack generate ls: something failed\nprogress: generate ls elapsed 120s phi 0.6\n' > job.err
msg=$(/usr/bin/python3 "$SRC/workflow/scripts/status_json.py" 1 job.err)
[ "$msg" = '{"exit_status": 1, "message": "granpack generate ls: something failed"}' ] || fail "status_json.py: $msg"
finish
