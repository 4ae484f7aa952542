#!/bin/bash
# Refuse an input file from outside the workflow (an experimental sample) unless it is exactly the file the
# configuration names: its sha256 must equal the configured one and, when the sample ships a SHA256SUMS,
# the line there for it. usage: check_source.sh FILE SHA256 [SUMSFILE]
set -euo pipefail
file=$1 want=$2 sumsfile=${3:-}
if [ "$want" = unknown ]; then
  echo "check_source: $file: no sha256 configured for it (set experiments[].sha256 to use it)" >&2; exit 1
fi
got=$(sha256sum -- "$file" | cut -d' ' -f1)
if [ "$got" != "$want" ]; then
  echo "check_source: $file: sha256 $got, expected $want (configured): refusing it" >&2; exit 1
fi
if [ -n "$sumsfile" ]; then
  listed=$(awk -v f="$(basename "$file")" '$2 == f || $2 == "*" f {print $1}' "$sumsfile")
  if [ -z "$listed" ]; then
    echo "check_source: $file: not listed in $sumsfile" >&2; exit 1
  fi
  if [ "$listed" != "$got" ]; then
    echo "check_source: $file: sha256 $got differs from $sumsfile ($listed): refusing it" >&2; exit 1
  fi
fi
echo "check_source: $file: sha256 $got verified${sumsfile:+ (also against $sumsfile)}" >&2
