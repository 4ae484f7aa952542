# Shared helpers for the command-line tests: sourced, not run. Each test script gets the granpack binary
# and the source directory as $1 and $2, works in a fresh temporary directory and fails on the first error.
set -uo pipefail
GRANPACK=$(realpath "$1")
SRC=$(realpath "$2")
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
cd "$WORK"
FAILS=0
fail() { echo "FAIL: $*" >&2; FAILS=$((FAILS + 1)); }

# expect_error NAME OUTFILE CMD...: CMD must exit non-zero, print exactly one line on stderr, and leave no
# OUTFILE (nor any temporary beside it).
expect_error() {
  local name=$1 out=$2; shift 2
  rm -f "$out"
  "$@" > stdout.txt 2> stderr.txt
  local rc=$?
  local lines; lines=$(wc -l < stderr.txt)
  [ $rc -ne 0 ] || fail "$name: exit status 0"
  [ "$lines" -eq 1 ] || fail "$name: $lines stderr lines: $(head -c 400 stderr.txt)"
  grep -q '^granpack' stderr.txt || fail "$name: the error is not granpack's own: $(head -c 200 stderr.txt)"
  [ ! -e "$out" ] || fail "$name: output $out was written"
  ls "$out".tmp.* >/dev/null 2>&1 && fail "$name: temporary left behind"
  [ $rc -ne 0 ] && [ "$lines" -eq 1 ] && echo "ok: $name -> $(cat stderr.txt)"
}

expect_ok() {
  local name=$1; shift
  "$@" > stdout.txt 2> stderr.txt || { fail "$name: exit status $? ($(head -c 400 stderr.txt))"; return; }
  echo "ok: $name"
}

finish() {
  if [ $FAILS -ne 0 ]; then echo "$FAILS failure(s)" >&2; exit 1; fi
  echo "all passed"
}
