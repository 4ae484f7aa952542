#!/bin/bash
# Figure text prints at 8 pt or more (tests/figures/check_print_size.py): the repository passes; a copy with
# a font under 8 pt, or with a figure wider than the paper prints it, fails and names the figure.
source "$(dirname "$0")/lib.bash"
CHECK=("/usr/bin/python3" "$SRC/tests/figures/check_print_size.py")
expect_ok "the repository's figures print at 8 pt or more" "${CHECK[@]}" "$SRC"
mkdir -p tree/paper && cp -r "$SRC/figures" tree/ && cp -r "$SRC/paper/paper.tex" "$SRC/paper/sections" tree/paper/
sed -i 's/^width = 3.4.*$/width = 5.0; height = 3.0/; 1a width = 5.0' tree/figures/fig2_delta.gp
sed -i '1a set key font ",6"' tree/figures/fig3_sigma.gp
"${CHECK[@]}" tree > out.txt 2>&1; rc=$?
if [ $rc -ne 1 ]; then fail "wide figure and small font: exit $rc: $(cat out.txt)"
elif ! grep -q 'fig2_delta is 5 in wide' out.txt; then fail "wide figure not named: $(cat out.txt)"
elif ! grep -q 'fig3_sigma.gp:2: font of 6 pt' out.txt; then fail "small font not named: $(cat out.txt)"
else echo "ok: a shrunk figure and a 6 pt font are named: $(tr '\n' ';' < out.txt)"; fi
finish
