#!/bin/bash
# Builds the paper from the SYNTHETIC fixture tables (tests/paper/fixtures) in a fresh directory: a test of the
# paper's build machinery (claims script, generated macros, LaTeX, reproducibility settings), not of physics.
# `make paper` never reads the fixtures.
#   tests/paper/build_fixture.sh TREE    (TREE is made anew: paper/, results/, figures/; PDF: TREE/paper/paper.pdf)
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
tree=$(realpath -m "$1")
rm -rf "$tree"
mkdir -p "$tree/paper"
# The paper's sources only (no build products of an earlier run in the working tree).
(cd "$root/paper" && cp -r --parents Makefile latexmkrc check-inputs.sh ./*.tex ./*.bib sections "$tree/paper/")
cp -r "$root/tests/paper/fixtures/results" "$root/tests/paper/fixtures/figures" "$tree/"
# The calibration with few draws (the machinery, not its rates: tests/paper/test_paper_claims.py checks those).
/usr/bin/python3 "$root/workflow/scripts/paper_calibration.py" --points "$tree/results/tables/points.tsv" \
  --global "$tree/results/tables/global.tsv" \
  --out "$tree/results/tables/claims_calibration.tsv" --simulations 20 --scan-simulations 10
/usr/bin/python3 "$root/workflow/scripts/paper_claims.py" --points "$tree/results/tables/points.tsv" \
  --global "$tree/results/tables/global.tsv" --cutoffs "$tree/figures/fig_cutoffs.tsv" \
  --calibration "$tree/results/tables/claims_calibration.tsv" --out-dir "$tree/results/paper/claims"
# The tables as workflow/rules/paper_common.smk (PAPER_TABLES) prints them: keep the options the same.
/usr/bin/python3 "$root/workflow/scripts/paper_table.py" "$tree/results/tables/stability.tsv" \
  "$tree/results/paper/stability-table.tex" --label tab:stability --caption-macro stabilitycaption \
  --widths 1.1,1.3,2.4,0.75,1.6
/usr/bin/python3 "$root/workflow/scripts/paper_table.py" "$tree/results/tables/precision.tsv" \
  "$tree/results/paper/precision-table.tex" --label tab:precision --caption-macro precisioncaption \
  --columns figure,quantity,relative,target,worst,worst_point,replicates,replicates_needed,met --digits 3 \
  --widths 1.1,1.2,0.9,0.7,0.7,1.4,1.15,1.15,0.5
"$root/tests/paper/fixture_figures.sh" "$tree"
make -s -C "$tree/paper"
