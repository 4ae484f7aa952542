#!/bin/bash
# make verify: rehash every intermediate the workflow made and name each one that changed since.
#   verify.sh                  the files of results/MANIFEST.sha256 (the last complete run)
#   verify.sh --sidecars       every sidecar under results/sha256/ (also the jobs of an unfinished run)
#   verify.sh --reference REF  also compare the manifest with a reference manifest (compare_manifest.py)
# Exit 0 when everything matches, 1 otherwise (each mismatch or missing file named on stderr).
set -euo pipefail
cd "$(dirname "$0")/../.."
manifest=results/MANIFEST.sha256
mode=manifest reference=
while [ $# -gt 0 ]; do
  case $1 in
    --sidecars) mode=sidecars; shift ;;
    --reference) reference=$2; shift 2 ;;
    *) echo "usage: verify.sh [--sidecars] [--reference MANIFEST]" >&2; exit 2 ;;
  esac
done
if [ $mode = sidecars ]; then
  mapfile -t files < <(find results/sha256 -name '*.sha256' -type f 2>/dev/null | sort)
  [ ${#files[@]} -gt 0 ] || { echo "verify: no sidecars under results/sha256 (nothing made yet)" >&2; exit 1; }
  n=$(cat "${files[@]}" | wc -l)
  workflow/scripts/sums.sh check "${files[@]}"
  echo "verify: $n files of ${#files[@]} sidecars match"
else
  [ -f $manifest ] || { echo "verify: no $manifest (run snakemake figures first)" >&2; exit 1; }
  workflow/scripts/sums.sh check $manifest
  echo "verify: all $(wc -l < $manifest) files of $manifest match"
fi
if [ -n "$reference" ]; then
  /usr/bin/python3 workflow/scripts/compare_manifest.py "$reference" $manifest
fi
