#!/bin/bash
# The overlap check (tests/figures/check_overlap.py) on figures drawn with the project's style: a label and a
# key beside the data pass; the same label on a data point, or a key box over the points, fail and are named;
# bad arguments exit 2. The CI step runs the same check on every smoke figure (.ci/run).
source "$(dirname "$0")/lib.bash"
CHECK=("/usr/bin/python3" "$SRC/tests/figures/check_overlap.py")
mkdir -p figures
ln -s "$SRC/figures/style.gp" figures/style.gp
printf 'series\trho\ty\n' > t.tsv
for i in $(seq 0 20); do printf 'ls_jammed\t%s\t%s\n' "0.$((30 + i))" "$((i % 5))" >> t.tsv; done
# One script, three placements of a label and of a key (variables at, keypos).
cat > fig.gp <<'GP'
load "figures/style.gp"
set tmargin at screen 0.88
set xrange [0.25:0.55]
set yrange [-1:6]
set label 1 "a label" at at_x, at_y center font ",8"
if (exists("keypos")) { eval "set key ".keypos }
eval strip
plot table using (pick("ls_jammed", "rho")):"y" with points ls 2 ps 1.5 title "LS jammed"
GP
render() {  # render NAME "gnuplot variables": NAME.png whole and NAME.dataonly.png
  gnuplot -e "table='t.tsv'; out='$1.png'; term='png'; $2" fig.gp &&
  gnuplot -e "table='t.tsv'; out='$1.dataonly.png'; term='png'; dataonly=1; $2" fig.gp
}
render clear "at_x=0.4; at_y=5.5" || fail "gnuplot (clear)"
render onpoint "at_x=0.33; at_y=3" || fail "gnuplot (onpoint)"
render keyin "at_x=0.4; at_y=5.5; keypos='at graph 0.8, graph 0.75 box opaque width 4 height 6'" || fail "gnuplot (keyin)"

expect_ok "label and key beside the data pass" "${CHECK[@]}" clear.png clear.dataonly.png
"${CHECK[@]}" onpoint.png onpoint.dataonly.png > out.txt 2>&1; rc=$?
if [ $rc -ne 1 ]; then fail "label on a point: exit $rc: $(cat out.txt)"
elif ! grep -q '^COLLIDES onpoint.png' out.txt; then fail "label on a point: not named: $(cat out.txt)"
else echo "ok: a label on a data point fails: $(cat out.txt)"; fi
"${CHECK[@]}" --figures . --dataonly . > out.txt 2>&1; rc=$?
if [ $rc -ne 1 ]; then fail "directory mode: exit $rc: $(cat out.txt)"
elif [ "$(grep -c '^COLLIDES' out.txt)" -ne 2 ] || ! grep -q '^COLLIDES ./keyin.png' out.txt || ! grep -q '^ok ./clear.png' out.txt; then
  fail "directory mode: want keyin and onpoint named, clear ok: $(cat out.txt)"
else echo "ok: directory mode names the key over the data and the label on a point, passes the clear one"; fi
"${CHECK[@]}" clear.png > out.txt 2>&1; rc=$?
[ $rc -eq 2 ] && grep -q '^granpack' out.txt && echo "ok: an unpaired image is refused" || fail "unpaired: exit $rc: $(cat out.txt)"
finish
