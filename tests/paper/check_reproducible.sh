#!/bin/bash
# Two builds of the paper from scratch must give the same PDF bytes, and each must pass check_pdf.sh.
#   tests/paper/check_reproducible.sh              two fresh clones of HEAD (committed work only), each running
#                                                  `make paper PROFILE=smoke` (workflow included): what CI runs
#   tests/paper/check_reproducible.sh --fixtures   two builds from the SYNTHETIC fixtures in two directories
#                                                  (the LaTeX side alone, in seconds; tests/cli/paper_machinery.sh)
# The two builds use different directories, so a path that leaked into the PDF would show. Exit 0 when the
# sha256 sums agree and both PDFs pass; otherwise say what differs.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
mode=${1:-clones}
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

case "$mode" in --fixtures|clones) ;; *) echo "usage: $0 [--fixtures]" >&2; exit 2 ;; esac
# The workflow reads ../shared (experimental data) beside the repository, as on the project's machines.
if [ "$mode" = clones ] && [ -d "$root/../shared" ]; then ln -s "$(cd "$root/../shared" && pwd)" "$work/shared"; fi
a=$(build a)
b=$(build b)
sum_a=$(sha256sum < "$a/paper/paper.pdf" | cut -d' ' -f1)
sum_b=$(sha256sum < "$b/paper/paper.pdf" | cut -d' ' -f1)
"$root/tests/paper/check_pdf.sh" "$a"
"$root/tests/paper/check_pdf.sh" "$b"
if [ "$sum_a" != "$sum_b" ]; then
  echo "check_reproducible: the two builds differ: $sum_a vs $sum_b" >&2
  cmp "$a/paper/paper.pdf" "$b/paper/paper.pdf" | head -1 >&2 || true
  exit 1
fi
echo "check_reproducible: two builds from scratch give the same PDF, sha256 $sum_a"
