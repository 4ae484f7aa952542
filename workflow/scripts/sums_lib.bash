# Sourced by job.sh and sums.sh, not run: the workflow's temporaries and the sealing of a sidecar, in the
# calling shell (no process but sha256sum and mv). The caller sets `sums_who` (its name, for messages) and
# `trap sums_cleanup EXIT`.
#   sums_temp FILE          an exclusive temporary beside FILE (noclobber opens with O_EXCL) under a name no
#                           one can predict, <file>.tmp.<host>.<pid>.<96 random bits>, with the mode a plain
#                           create gives; sets $tmp; removed at exit unless renamed by then
#   sums_seal SUMS FILE...  write SUMS (sha256sum lines, repository-relative paths) atomically
sums_temps=()
sums_cleanup() {
  local left=() t
  for t in "${sums_temps[@]}"; do [ ! -e "$t" ] || left+=("$t"); done
  [ ${#left[@]} -eq 0 ] || rm -f -- "${left[@]}"
}
sums_temp() {
  local random
  # $SRANDOM: 32 bits from getrandom(2) (bash >= 5.1); older shells take 64 bits from /dev/urandom
  if [ -n "${SRANDOM:-}" ]; then printf -v random '%08x%08x%08x' "$SRANDOM" "$SRANDOM" "$SRANDOM"
  else random=$(od -An -N12 -tx1 /dev/urandom); random=${random//[^0-9a-f]/}; fi
  tmp=$1.tmp.${HOSTNAME//[^A-Za-z0-9-]/_}.$$.$random
  set -o noclobber
  if ! { true > "$tmp"; } 2> /dev/null; then
    echo "$sums_who: cannot create a temporary beside $1" >&2; exit 1
  fi
  set +o noclobber
  sums_temps+=("$tmp")
}
sums_seal() {
  local sums=$1 f; shift
  [ $# -gt 0 ] || { echo "sums.sh: nothing to seal into $sums" >&2; exit 2; }
  for f in "$@"; do
    case $f in /*) echo "sums.sh: $f: paths must be repository-relative" >&2; exit 2 ;; esac
    [ -f "$f" ] || { echo "sums.sh: $f: no such file to seal" >&2; exit 1; }
  done
  [ "${sums%/*}" = "$sums" ] || [ -d "${sums%/*}" ] || mkdir -p -- "${sums%/*}"
  sums_temp "$sums"
  sha256sum -- "$@" >> "$tmp"
  mv -T -- "$tmp" "$sums"
}
