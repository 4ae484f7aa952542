#!/bin/bash
# SYNTHETIC figures for the paper-machinery test: one PDF per figure the paper asks for, each saying on its face
# that it is a fixture. Never used by `make paper` (the workflow draws the real ones).
#   tests/paper/fixture_figures.sh TREE    (TREE has paper/ and gets figures/)
set -euo pipefail
tree=$(realpath -m "$1")
mkdir -p "$tree/figures"
"$tree/paper/check-inputs.sh" --list | sed -n 's|^figures/\(.*\)\.pdf$|\1|p' | while read -r id; do
  gnuplot <<GP
set terminal pdfcairo size 12cm,8cm font "Helvetica,10"
set output "$tree/figures/$id.pdf"
set title "SYNTHETIC FIXTURE ($id): not a result" noenhanced
set xlabel "rho"
unset key
plot [0:0.74] x*(0.74-x) with lines
GP
done
