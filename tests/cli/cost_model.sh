#!/bin/bash
# Unit tests of the cost model, its fit from make bench and the SLURM limits check
# (tests/workflow/test_cost_model.py), run by Debian's /usr/bin/python3 as the workflow runs them.
source "$(dirname "$0")/lib.bash"
if /usr/bin/python3 "$SRC/tests/workflow/test_cost_model.py" > out.txt 2>&1; then
  tail -3 out.txt
else
  cat out.txt >&2
  fail "cost model unit tests"
fi
finish
