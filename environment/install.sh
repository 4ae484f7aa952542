#!/bin/bash
# Installs the Debian 12 packages in environment/debian-packages.txt that are missing, and records the
# versions found in environment/found-versions.txt (git-ignored: it describes this machine, not the project).
# Idempotent: with everything present it installs nothing. Needs root, or sudo.
#   environment/install.sh           install what is missing
#   environment/install.sh --check   exit 1 if anything is missing, install nothing
#   environment/install.sh --list cluster-packages.txt [--check]   another list of this folder (the SLURM
#                                    test's; its versions go to found-versions-cluster-packages.txt)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
list=debian-packages.txt found=found-versions.txt
if [ "${1:-}" = "--list" ]; then list=$2 found=found-versions-${2%.txt}.txt; shift 2; fi
mapfile -t wanted < <(grep -v '^\s*#' "$here/$list" | awk 'NF {print $1}')

missing=()
for p in "${wanted[@]}"; do
  dpkg-query -W -f='${db:Status-Status}' "$p" 2>/dev/null | grep -qx installed || missing+=("$p")
done

if [ "${1:-}" = "--check" ]; then
  [ ${#missing[@]} -eq 0 ] || { echo "environment: missing packages: ${missing[*]}" >&2; exit 1; }
  exit 0
fi

if [ ${#missing[@]} -gt 0 ]; then
  echo "environment: installing ${#missing[@]} Debian package(s): ${missing[*]}" >&2
  if [ "$(id -u)" = 0 ]; then sudo=(); elif command -v sudo >/dev/null; then sudo=(sudo); else
    echo "environment: need root or sudo to install: ${missing[*]}" >&2; exit 1; fi
  export DEBIAN_FRONTEND=noninteractive
  "${sudo[@]}" apt-get update -qq
  "${sudo[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

{
  echo "# Debian packages found by environment/install.sh (package version)"
  for p in "${wanted[@]}"; do printf '%s %s\n' "$p" "$(dpkg-query -W -f='${Version}' "$p")"; done
} > "$here/$found"
