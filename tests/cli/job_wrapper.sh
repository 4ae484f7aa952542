#!/bin/bash
# workflow/scripts/job.sh, the wrapper of every workflow job, on its own (no snakemake): what it leaves on
# success, on failure, on an allowed failure, on a changed input and on a hostile target, and that a killed
# earlier attempt's temporaries are removed. Repository-relative paths, as the workflow gives them.
source "$(dirname "$0")/lib.bash"
JOB=$SRC/workflow/scripts/job.sh
umask 022
mkdir -p in

# 1. Success: stdout stored, the command's own timing record kept (an old one removed first), GNU time's
#    record, the sidecar.
mkdir -p out t && printf stale > out/o.json.tmp.oldhost.1.abc && printf '{"old": 1}\n' > t/o.json
expect_ok "a job runs" "$JOB" --stdout out/o.json --timing t/o.json --rusage r/o.tsv --seal s/o.sha256 \
  --sealed out/o.json -- sh -c 'test ! -e t/o.json && printf "{\"wall_seconds\": 0.5}\n" > t/o.json &&
  printf "{\"n\": 3, \"x\": 1.0000000000000002}\n"'
[ "$(cat out/o.json)" = '{"n": 3, "x": 1.0000000000000002}' ] || fail "stored JSON: $(cat out/o.json)"
[ "$(cat t/o.json)" = '{"wall_seconds": 0.5}' ] || fail "timing JSON: $(cat t/o.json)"
[ "$(head -n 1 r/o.tsv)" = "$(printf 'wall_s\tuser_s\tsys_s\tmax_rss_kb')" ] || fail "rusage header: $(head -n 1 r/o.tsv)"
[ "$(wc -l < r/o.tsv)" -eq 2 ] || fail "rusage lines: $(cat r/o.tsv)"
[ "$(cat s/o.sha256)" = "$(sha256sum out/o.json)" ] || fail "sidecar: $(cat s/o.sha256)"
[ "$(stat -c %a out/o.json)" = 644 ] || fail "mode $(stat -c %a out/o.json), a plain create under umask 022 gives 644"
[ ! -e out/o.json.tmp.oldhost.1.abc ] || fail "a stale temporary was kept"
ls out t r s | grep -q '\.tmp\.' && fail "a temporary was left: $(ls out t r s)"
echo "ok: outputs, timing record, rusage record, sidecar, mode; stale temporary and old record removed"
"$JOB" --stdout out/n.json --timing t/n.json -- printf '{}\n' > /dev/null 2> err.txt && fail "a missing timing record passed"
grep -q "wrote no timing record t/n.json" err.txt || fail "the missing record is not named: $(cat err.txt)"
expect_ok "an allowed failure's timing record" "$JOB" --allow-failure st/t.json --stdout out/t.json --timing t/t.json \
  -- sh -c 'exit 5'
[ "$(cat t/t.json)" = '{}' ] || fail "allowed failure's timing record: $(cat t/t.json)"
echo "ok: a success without its timing record fails; an allowed failure gets {}"

# 2. The inputs' sidecars are checked: a changed input stops the job before it runs, naming the file.
printf 'data\n' > in/a.txt
sha256sum in/a.txt > in/a.sha256
expect_ok "a checked input passes" "$JOB" --check in/a.sha256 --stdout out/c.txt -- cat in/a.txt
[ "$(cat out/c.txt)" = data ] || fail "stdout of the checked job: $(cat out/c.txt)"
printf 'Data\n' > in/a.txt
"$JOB" --check in/a.sha256 --stdout out/d.txt -- touch ran > /dev/null 2> err.txt && fail "ran on a changed input"
grep -q "in/a.txt: MISMATCH against in/a.sha256" err.txt || fail "the mismatch is not named: $(cat err.txt)"
[ ! -e ran ] && [ ! -e out/d.txt ] || fail "the command ran or left its output"
"$JOB" --check in/none.sha256 -- true > /dev/null 2> err.txt && fail "ran without a sidecar"
grep -q "in/none.sha256: no sidecar" err.txt || fail "a missing sidecar is not named: $(cat err.txt)"
echo "ok: changed input and missing sidecar refused, named"

# 3. A failing command: its status, no output, no sidecar, no temporary.
"$JOB" --stdout out/f.json --rusage r/f.tsv --seal s/f.sha256 --sealed out/f.json -- sh -c 'echo "{}"; exit 3' \
  > /dev/null 2> err.txt
rc=$?
[ $rc -eq 3 ] || fail "exit status $rc, not the command's 3"
[ ! -e out/f.json ] && [ ! -e s/f.sha256 ] || fail "a failed job left its output or sidecar"
ls out s r | grep -q '\.tmp\.' && fail "a failed job left a temporary: $(ls out s r)"
# GNU time adds a line of its own when the command fails: the record keeps the header and the measurement only.
[ "$(wc -l < r/f.tsv)" -eq 2 ] && [ "$(head -n 1 r/f.tsv)" = "$(head -n 1 r/o.tsv)" ] || fail "failed job's record: $(cat r/f.tsv)"
echo "ok: a failure leaves nothing but its record"

# 4. An allowed failure: the status file gets the exit status and the last stderr line; what exists is sealed.
expect_ok "an allowed failure" "$JOB" --allow-failure st/a.json --seal s/a.sha256 --sealed out/never.h5 \
  --sealed st/a.json -- sh -c 'echo "progress: 5%" >&2; echo "granpack: it broke" >&2; exit 4'
[ "$(cat st/a.json)" = '{"exit_status": 4, "message": "granpack: it broke"}' ] || fail "status: $(cat st/a.json)"
[ "$(cat s/a.sha256)" = "$(sha256sum st/a.json)" ] || fail "allowed-failure sidecar: $(cat s/a.sha256)"
ls st s | grep -q '\.tmp\.' && fail "an allowed failure left a temporary: $(ls st s)"
echo "ok: an allowed failure is recorded and sealed"

# 5. A target that exists and is not a regular file is refused, and nothing runs.
mkdir -p out/dir.json
"$JOB" --stdout out/dir.json -- touch ran > /dev/null 2> err.txt && fail "wrote over a directory"
grep -q "refusing to write out/dir.json" err.txt || fail "no refusal: $(cat err.txt)"
ln -s ../in/a.txt out/link.json
"$JOB" --stdout out/link.json -- true > /dev/null 2> err.txt && fail "wrote through a symbolic link"
[ "$(cat in/a.txt)" = Data ] || fail "the link's target was changed"
[ ! -e ran ] || fail "the command ran"
echo "ok: directory and symbolic-link targets refused"

# 6. Bad usage.
"$JOB" --stdout x -- > /dev/null 2> err.txt && fail "ran with no command"
grep -q "no command" err.txt || fail "no usage error: $(cat err.txt)"
"$JOB" --bogus 1 -- true > /dev/null 2> err.txt && fail "accepted an unknown option"
"$JOB" --seal s/abs.sha256 --sealed "$PWD/in/a.txt" -- true > /dev/null 2> err.txt && fail "sealed an absolute path"
grep -q "must be repository-relative" err.txt || fail "absolute path not refused: $(cat err.txt)"
echo "ok: usage errors"

finish
