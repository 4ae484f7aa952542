#!/bin/bash
# Unit tests of the workflow's aggregation scripts (tests/workflow/test_workflow_scripts.py), run by the
# interpreter the workflow runs them with: Debian's /usr/bin/python3, standard library only.
source "$(dirname "$0")/lib.bash"
if /usr/bin/python3 "$SRC/tests/workflow/test_workflow_scripts.py" > out.txt 2>&1; then
  tail -3 out.txt
else
  cat out.txt >&2
  fail "workflow script unit tests"
fi
finish
