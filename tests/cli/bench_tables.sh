#!/bin/bash
# Unit tests of make bench's table generator (tests/bench/test_tables.py), run by Debian's /usr/bin/python3.
source "$(dirname "$0")/lib.bash"
if /usr/bin/python3 "$SRC/tests/bench/test_tables.py" > out.txt 2>&1; then
  tail -3 out.txt
else
  cat out.txt >&2
  fail "bench table generator unit tests"
fi
finish
