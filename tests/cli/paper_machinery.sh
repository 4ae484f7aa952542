#!/bin/bash
# The paper's build machinery, on the SYNTHETIC fixtures (tests/paper/fixtures; never used by `make paper`):
# the claims estimators and verdict rules (tests/paper/test_paper_claims.py), two LaTeX builds in different
# directories giving identical bytes with every figure and claim in the PDF (check_reproducible.sh --fixtures),
# and loud failures when a figure or a generated number is missing.
source "$(dirname "$0")/lib.bash"

expect_ok "claims estimators and verdict rules" /usr/bin/python3 "$SRC/tests/paper/test_paper_claims.py"
expect_ok "figure provenance and tables" /usr/bin/python3 "$SRC/tests/paper/test_paper_provenance.py"
expect_ok "two fixture builds, same bytes, figures and claims present" \
  "$SRC/tests/paper/check_reproducible.sh" --fixtures

# A missing figure stops the build before LaTeX, naming the file.
"$SRC/tests/paper/build_fixture.sh" tree > build.log 2>&1 || fail "fixture build: $(tail -5 build.log)"
rm tree/figures/fig4_k.pdf tree/paper/paper.pdf
if make -s -C tree/paper > out.txt 2>&1; then fail "missing figure: the build succeeded"
elif ! grep -q "figures/fig4_k.pdf" out.txt; then fail "missing figure: not named: $(head -3 out.txt)"
else echo "ok: a missing figure fails the build and is named"; fi
[ ! -e tree/paper/paper.pdf ] || fail "missing figure: a PDF was written"

# A generated number that no file defines stops LaTeX with its key; so does a workflow macro.
"$SRC/tests/paper/fixture_figures.sh" tree
cp tree/results/paper/provenance.tex provenance.tex
sed -i '/gpset{fig\/fig4_k\/cpu}/d' tree/results/paper/provenance.tex
if make -s -C tree/paper > out.txt 2>&1; then fail "missing number: the build succeeded"
elif ! grep -q "generated number \`fig/fig4_k/cpu' is missing" out.txt; then
  fail "missing number: not named: $(head -5 out.txt)"
else echo "ok: a missing generated number fails the build and is named"; fi
[ ! -e tree/paper/paper.pdf ] || fail "missing number: a PDF was written"
cp provenance.tex tree/results/paper/provenance.tex
sed -i '/gpStaticN/d' tree/results/paper/numbers.tex
if make -s -C tree/paper > out.txt 2>&1; then fail "missing workflow macro: the build succeeded"
elif ! grep -q 'Undefined control sequence' out.txt; then fail "missing workflow macro: $(head -5 out.txt)"
else echo "ok: a missing workflow macro fails the build"; fi
[ ! -e tree/paper/paper.pdf ] || fail "missing workflow macro: a PDF was written"
finish
