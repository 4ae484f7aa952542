#!/bin/bash
# Checks a built paper for what CI requires: every figure the sources ask for (\gpfigure) was included
# (paper.log) and shows its provenance bracket in the text, and the claims table is in the PDF with every claim
# of results/paper/claims/claims.tsv and its verdict. Text comes from pdftotext.
#   tests/paper/check_pdf.sh [TREE]    TREE holds paper/paper.pdf, paper/paper.log and results/paper/claims/claims.tsv
#                                     (default: the repository)
set -uo pipefail
tree=${1:-$(cd "$(dirname "$0")/../.." && pwd)}
pdf=$tree/paper/paper.pdf log=$tree/paper/paper.log claims=$tree/results/paper/claims/claims.tsv
fails=0
fail() { echo "check_pdf: $*" >&2; fails=$((fails + 1)); }
for f in "$pdf" "$log" "$claims"; do [ -f "$f" ] || { echo "check_pdf: missing $f" >&2; exit 1; }; done
text=$(pdftotext -enc UTF-8 "$pdf" - | tr -s '[:space:]' ' ') || { echo "check_pdf: pdftotext failed" >&2; exit 1; }

figures=$("$tree/paper/check-inputs.sh" --list | sed -n 's|^figures/\(.*\)\.pdf$|\1|p')
[ -n "$figures" ] || fail "the paper's sources ask for no figure"
n=0
for id in $figures; do
  n=$((n + 1))
  grep -q "<\.\./figures/$id\.pdf" "$log" || fail "figure $id.pdf was not included (paper.log)"
  grep -qF "[$id: profile" <<<"$text" || fail "figure $id: no provenance bracket '[$id: profile ...' in the text"
done

# The table's rows: in the layout text, a row's first line holds its id (start of the method cell) and its
# verdict (the last cell).
grep -qF "Claims of the original" <<<"$text" || fail "no claims table caption"
layout=$(pdftotext -enc UTF-8 -layout "$pdf" - | sed 's/[[:space:]]*$//')
rows=0
while IFS=$'\t' read -r id group verdict _; do
  [ "$id" = id ] && continue
  rows=$((rows + 1))
  line=$(grep -F "[$id]" <<<"$layout" | head -1)
  if [ -z "$line" ]; then fail "claim $id: not in the claims table"; continue; fi
  [[ "$line" =~ [[:space:]](reproduced|partly|not)$ ]] || { fail "claim $id: its row has no verdict"; continue; }
  [ "${BASH_REMATCH[1]}" = "$verdict" ] || fail "claim $id: the PDF says ${BASH_REMATCH[1]}, claims.tsv $verdict"
done < "$claims"
[ $rows -gt 0 ] || fail "claims.tsv has no claims"

if [ $fails -ne 0 ]; then echo "check_pdf: $fails failure(s)" >&2; exit 1; fi
echo "check_pdf: $n figures and $rows claims present in $pdf"
