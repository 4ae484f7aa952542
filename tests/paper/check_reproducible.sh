#!/bin/bash
# Two builds of the paper from scratch must give the same PDF bytes, and each must pass check_pdf.sh.
#   tests/paper/check_reproducible.sh              two fresh clones of HEAD (committed work only), each running
#                                                  `make paper PROFILE=smoke` (workflow included)
#   tests/paper/check_reproducible.sh --against-tree
#                                                  this tree's own paper/paper.pdf, which must have been built
#                                                  from scratch from HEAD (CI: a clean clone, after its smoke
#                                                  run), against one fresh clone: what CI runs
#   tests/paper/check_reproducible.sh --fixtures   two builds from the SYNTHETIC fixtures in two directories
#                                                  (the LaTeX side alone, in seconds; tests/cli/paper_machinery.sh)
# The builds use different directories, so a path that leaked into the PDF would show.
#
# Timings are measurements, not results: the CPU time in each figure's caption and the speed chart come from
# the run's GNU time records (results/timing/), which differ between any two runs. So the second build is
# first made wholly from scratch, then given the first build's timing records, and the rules that read them
# (aggregate_speed, the speed chart, paper_provenance) are rerun: its PDF must then equal the first one byte for
# byte, which holds only if every packing, analysis, table, figure and claim was regenerated identically and
# LaTeX added nothing of its own (no date, path or ID). Exit 0 when the sha256 sums agree and both PDFs pass.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
mode=${1:-clones}
case "$mode" in --fixtures|--against-tree|clones) ;; *) echo "usage: $0 [--fixtures|--against-tree]" >&2; exit 2 ;; esac
work=$(mktemp -d /tmp/paper-repro.XXXXXX)
trap 'rm -rf "$work"' EXIT

build() {  # build NAME -> the tree that holds paper/paper.pdf
  local tree=$work/$1
  if [ "$mode" = --fixtures ]; then
    "$root/tests/paper/build_fixture.sh" "$tree" >"$work/$1.log" 2>&1 || { cat "$work/$1.log" >&2; return 1; }
  else
    git clone -q "$root" "$tree"
    make -C "$tree" paper PROFILE=smoke >"$work/$1.log" 2>&1 || { tail -40 "$work/$1.log" >&2; return 1; }
  fi
  echo "$tree"
}

same_timings() {  # same_timings FROM TO: TO's paper rebuilt with FROM's timing records
  local from=$1 to=$2
  [ -d "$from/results/timing" ] || { echo "check_reproducible: $from has no results/timing" >&2; return 1; }
  rm -rf "$to/results/timing"
  cp -r "$from/results/timing" "$to/results/timing"  # new mtimes: newer than what made them, so no job reruns
  (cd "$to" && snakemake --profile workflow/profiles/local paper --config profile=smoke \
     --forcerun aggregate_speed plot paper_provenance && make -C paper) >"$work/timings.log" 2>&1 \
    || { tail -40 "$work/timings.log" >&2; return 1; }
}

if [ "$mode" = --against-tree ]; then
  a=$root
  [ -f "$a/paper/paper.pdf" ] || { echo "check_reproducible: no $a/paper/paper.pdf (run make paper PROFILE=smoke)" >&2; exit 1; }
  [ -z "$(git -C "$a" status --porcelain --untracked-files=no)" ] \
    || { echo "check_reproducible: $a has uncommitted changes; its PDF is not HEAD's" >&2; exit 1; }
  # latexmk does not rebuild for a new commit date alone: a PDF dated otherwise was built before HEAD.
  head_date=$(date -u -d "@$(git -C "$a" log -1 --format=%ct)" +%Y-%m-%dT%H:%M:%SZ)
  pdf_date=$(pdfinfo -isodates "$a/paper/paper.pdf" | sed -n 's/^CreationDate: *//p')
  [ "$pdf_date" = "$head_date" ] || { echo "check_reproducible: $a/paper/paper.pdf is dated $pdf_date, HEAD" \
    "$head_date: rebuild it (make -C paper clean; make paper PROFILE=smoke)" >&2; exit 1; }
else
  a=$(build a)
fi
b=$(build b)
"$root/tests/paper/check_pdf.sh" "$a"
"$root/tests/paper/check_pdf.sh" "$b"
sum_a=$(sha256sum < "$a/paper/paper.pdf" | cut -d' ' -f1)
sum_b=$(sha256sum < "$b/paper/paper.pdf" | cut -d' ' -f1)
if [ "$mode" != --fixtures ]; then
  if [ "$sum_a" = "$sum_b" ]; then
    echo "check_reproducible: identical even with each build's own timings"
  else
    echo "check_reproducible: the builds differ as made (each has its own CPU times); giving the second the" \
         "first one's timing records"
    same_timings "$a" "$b"
    sum_b=$(sha256sum < "$b/paper/paper.pdf" | cut -d' ' -f1)
  fi
fi
if [ "$sum_a" != "$sum_b" ]; then
  echo "check_reproducible: the two builds differ: $sum_a vs $sum_b" >&2
  cmp "$a/paper/paper.pdf" "$b/paper/paper.pdf" | head -1 >&2 || true
  exit 1
fi
echo "check_reproducible: two builds from scratch give the same PDF, sha256 $sum_a"
