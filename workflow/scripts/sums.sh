#!/bin/bash
# The sha256 sidecars of the workflow's intermediates. Every job seals what it made into one sidecar
# (sha256sum format, repository-relative paths) under results/sha256/; consumers check the sidecars of what
# they read; results/MANIFEST.sha256 is the union of all sidecars and `make verify` rehashes it.
#   sums.sh seal SUMS FILE...   write SUMS (atomically) with one line per FILE
#   sums.sh check SUMS...       rehash the files SUMS lists; name every mismatch or missing file; exit 1 if any
set -euo pipefail
cmd=${1:-}; shift || true
case $cmd in
  seal)
    sums=$1; shift
    [ $# -gt 0 ] || { echo "sums.sh: nothing to seal into $sums" >&2; exit 2; }
    for f in "$@"; do
      case $f in /*) echo "sums.sh: $f: paths must be repository-relative" >&2; exit 2 ;; esac
      [ -f "$f" ] || { echo "sums.sh: $f: no such file to seal" >&2; exit 1; }
    done
    [ "${sums%/*}" = "$sums" ] || [ -d "${sums%/*}" ] || mkdir -p -- "${sums%/*}"
    # exclusive, unpredictable temporary beside the sidecar (noclobber opens with O_EXCL), as job.sh's;
    # removed on failure
    # $SRANDOM: 32 bits from getrandom(2) (bash >= 5.1); older shells take 64 bits from /dev/urandom
    if [ -n "${SRANDOM:-}" ]; then printf -v random '%08x%08x%08x' "$SRANDOM" "$SRANDOM" "$SRANDOM"
    else random=$(od -An -N12 -tx1 /dev/urandom); random=${random//[^0-9a-f]/}; fi
    tmp=$sums.tmp.${HOSTNAME//[^A-Za-z0-9-]/_}.$$.$random
    set -o noclobber
    { true > "$tmp"; } 2> /dev/null || { echo "sums.sh: cannot create a temporary beside $sums" >&2; exit 1; }
    set +o noclobber
    trap 'rm -f -- "$tmp"' EXIT
    sha256sum -- "$@" >> "$tmp"
    mv -T -- "$tmp" "$sums"
    trap - EXIT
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
