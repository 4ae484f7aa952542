#!/bin/bash
# The sha256 sidecars of the workflow's intermediates. Every job seals what it made into one sidecar
# (sha256sum format, repository-relative paths) under results/sha256/; consumers check the sidecars of what
# they read; results/MANIFEST.sha256 is the union of all sidecars and `make verify` rehashes it.
#   sums.sh seal SUMS FILE...   write SUMS (atomically) with one line per FILE
#   sums.sh check SUMS...       rehash the files SUMS lists; name every mismatch or missing file; exit 1 if any
set -euo pipefail
here=${0%/*}
[ "$here" != "$0" ] || here=.
source "$here/sums_lib.bash"
sums_who=sums.sh
trap sums_cleanup EXIT
cmd=${1:-}; shift || true
case $cmd in
  seal)
    sums=$1; shift
    sums_seal "$sums" "$@"
    ;;
  check)
    bad=0
    for sums in "$@"; do
      [ -f "$sums" ] || { echo "checksum: $sums: no sidecar (the file was not made by this workflow, or its job did not finish)" >&2; bad=1; continue; }
      # sha256sum prints "path: FAILED" or "path: FAILED open or read" for each bad line.
      if ! out=$(sha256sum --check --strict --quiet -- "$sums" 2>&1); then
        while IFS= read -r line; do
          [ -n "$line" ] || continue
          case $line in
            *": FAILED open or read") echo "checksum: ${line%: FAILED open or read}: missing (listed in $sums)" >&2 ;;
            *": FAILED") echo "checksum: ${line%: FAILED}: MISMATCH against $sums (changed after it was made)" >&2 ;;
            sha256sum:*WARNING*) ;;
            *) echo "checksum: $line" >&2 ;;
          esac
        done <<< "$out"
        bad=1
      fi
    done
    exit $bad
    ;;
  *) echo "usage: sums.sh seal SUMS FILE... | sums.sh check SUMS..." >&2; exit 2 ;;
esac
