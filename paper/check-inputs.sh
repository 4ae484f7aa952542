#!/bin/bash
# Lists the generated files the paper needs (every \gpfigure and \gpinput in paper/*.tex and
# paper/sections/*.tex) and fails, naming all that are missing, before LaTeX runs.
#   paper/check-inputs.sh           check, from the paper directory or anywhere
#   paper/check-inputs.sh --list    print the needed paths, relative to the repository root
set -euo pipefail
cd "$(dirname "$0")"
needed() {
  cat ./*.tex sections/*.tex | sed 's/%.*//' | {
    grep -oE '\\gpfigure\{[^}]+\}' | sed -E 's/\\gpfigure\{(.*)\}/figures\/\1.pdf/' || true
  }
  cat ./*.tex sections/*.tex | sed 's/%.*//' | {
    grep -oE '\\gpinput\{[^}]+\}' | sed -E 's/\\gpinput\{\.\.\/(.*)\}/\1/' || true
  }
}
if [ "${1:-}" = "--list" ]; then needed | sort -u; exit 0; fi
missing=()
while read -r f; do [ -f "../$f" ] || missing+=("$f"); done < <(needed | sort -u)
if [ ${#missing[@]} -gt 0 ]; then
  echo "paper: ${#missing[@]} generated input(s) missing (run the workflow: make paper):" >&2
  printf '  %s\n' "${missing[@]}" >&2
  exit 1
fi
