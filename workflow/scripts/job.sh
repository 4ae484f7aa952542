#!/bin/bash
# How every workflow job that runs an executable touches files, in one place, so that no rule can forget it:
#   1. before running, check each input against the sha256 sidecar written when it was made (a changed or
#      corrupted intermediate stops the job with its name, instead of flowing silently into a figure);
#   2. run the command under GNU time (exact CPU seconds and peak memory of this process tree, for the
#      speed-against-accuracy chart; snakemake's benchmark: samples CPU only every 30 s);
#   3. capture its stdout atomically (temporary + rename); granpack's keys that differ between identical runs
#      (wall_seconds, *_per_second) are its own --timing record, outside the checksummed files;
#   4. on success, write the sidecar of the outputs: sha256sum lines with repository-relative paths.
# A job killed at any point leaves either complete files or temporaries that snakemake's incomplete
# marking and the next run discard; a sidecar is written last, so a file without one is never trusted.
#
# It runs once per job, so it starts as few processes as it can (its cost: make bench, section workflow):
# temporaries are created by bash itself (noclobber: O_EXCL), directories only when missing, all sidecars
# checked by one sha256sum (sums.sh names the culprit only when that fails), stderr copied only when a
# failure is allowed. The files it leaves are the same bytes as ever.
#
# usage: job.sh [--check SUMS]... [--stdout FILE [--timing FILE]] [--rusage FILE]
#               [--seal SUMS --sealed FILE...] [--allow-failure STATUS] -- COMMAND [ARGS...]
#   --timing FILE           the timing record COMMAND writes itself (granpack ... --json --timing FILE): an
#                           old one is removed first, a successful COMMAND must leave it, and after an
#                           allowed failure it is {} if COMMAND wrote none.
#   --allow-failure STATUS  a failing COMMAND is a result, not an error (where methods fail): its exit
#                           status and last stderr line go to STATUS (JSON), the job succeeds, and only the
#                           --sealed files that exist are sealed.
set -euo pipefail
here=${0%/*}
[ "$here" != "$0" ] || here=.
checks=() sealed=() stdout= timing= rusage= seal= allow=
while [ $# -gt 0 ]; do
  case $1 in
    --check) checks+=("$2"); shift 2 ;;
    --stdout) stdout=$2; shift 2 ;;
    --timing) timing=$2; shift 2 ;;
    --rusage) rusage=$2; shift 2 ;;
    --seal) seal=$2; shift 2 ;;
    --sealed) sealed+=("$2"); shift 2 ;;
    --allow-failure) allow=$2; shift 2 ;;
    --) shift; break ;;
    *) echo "job.sh: unknown option $1" >&2; exit 2 ;;
  esac
done
[ $# -gt 0 ] || { echo "job.sh: no command" >&2; exit 2; }
[ -z "$timing" ] || [ -n "$stdout" ] || { echo "job.sh: --timing needs --stdout" >&2; exit 2; }

if [ ${#checks[@]} -gt 0 ]; then
  all_there=1
  for s in "${checks[@]}"; do [ -f "$s" ] || all_there=0; done
  # One sha256sum for every sidecar; on any failure sums.sh checks again, naming each missing or changed file.
  if [ $all_there = 0 ] || ! sha256sum --check --strict --quiet -- "${checks[@]}" > /dev/null 2>&1; then
    "$here/sums.sh" check "${checks[@]}"
    # sums.sh found no fault the first check saw (a file changed between the two): still refuse to run.
    echo "job.sh: the inputs' checksums changed while they were checked: ${checks[*]}" >&2; exit 1
  fi
fi

# Temporaries a killed earlier attempt left beside the outputs (<file>.tmp.*): never trusted, removed.
shopt -s nullglob
stale=()
for f in "$stdout" "$timing" "$rusage" "$seal" "$allow" "${sealed[@]}"; do
  [ -z "$f" ] || stale+=("$f".tmp.*)
done
shopt -u nullglob
[ ${#stale[@]} -eq 0 ] || rm -f -- "${stale[@]}"

# Every temporary: beside its target (sums_lib.bash: exclusive, unpredictable, the mode of a plain create); a
# target that exists and is not a regular file is refused (docs/io-rules.md).
source "$here/sums_lib.bash"
sums_who=job.sh
trap sums_cleanup EXIT
refuse_odd() {
  if [ -L "$1" ] || { [ -e "$1" ] && [ ! -f "$1" ]; }; then
    echo "job.sh: refusing to write $1: it exists and is not a regular file" >&2; exit 1
  fi
}
temp_beside() { refuse_odd "$1"; sums_temp "$1"; }
# The outputs' folders (only those missing: a mkdir is a process).
for f in "$stdout" "$timing" "$rusage" "$seal" "$allow"; do
  [ -z "$f" ] || [ "${f%/*}" = "$f" ] || [ -d "${f%/*}" ] || mkdir -p -- "${f%/*}"
done
# An old timing record is never taken for this run's (snakemake has removed it already, as a rule's output).
if [ -n "$timing" ]; then refuse_odd "$timing"; [ ! -e "$timing" ] || rm -f -- "$timing"; fi
tmp_err=
[ -z "$allow" ] || { temp_beside "$allow"; tmp_err=$tmp; }
tmp_out=
if [ -n "$stdout" ]; then temp_beside "$stdout"; tmp_out=$tmp; fi

timer=()
header='wall_s\tuser_s\tsys_s\tmax_rss_kb\n'
if [ -n "$rusage" ]; then
  # The record's header first; GNU time appends its line (-a), so a successful job's record is complete as is.
  temp_beside "$rusage"; tmp_rusage=$tmp; printf "$header" >> "$tmp_rusage"
  timer=(command time -a -f '%e\t%U\t%S\t%M' -o "$tmp_rusage")
fi
set +e
if [ -n "$allow" ]; then
  if [ -n "$stdout" ]; then
    "${timer[@]}" "$@" > "$tmp_out" 2> >(tee "$tmp_err" >&2)
  else
    "${timer[@]}" "$@" 2> >(tee "$tmp_err" >&2)
  fi
elif [ -n "$stdout" ]; then
  "${timer[@]}" "$@" > "$tmp_out"
else
  "${timer[@]}" "$@"
fi
status=$?
set -e
[ -z "$allow" ] || wait  # the stderr tee
if [ -n "$rusage" ]; then
  lines=() last=
  while IFS= read -r line || [ -n "$line" ]; do lines+=("$line"); last=$line; done < "$tmp_rusage"
  if [ ${#lines[@]} -gt 2 ]; then
    # GNU time prefixes a line when the command fails; the record is its last line.
    temp_beside "$rusage"
    printf "$header%s\n" "$last" >> "$tmp"
    rm -f -- "$tmp_rusage"
    tmp_rusage=$tmp
  fi
  [ ${#lines[@]} -lt 2 ] || mv -- "$tmp_rusage" "$rusage"
fi
# Test-only (tests/cluster/slurm_local.sh; unset in normal use): the first job sealing the file named by
# GRANPACK_TEST_DELAY_OUTPUT pauses GRANPACK_TEST_DELAY_SECONDS between its command and its outputs, so that a
# test can kill it mid-way; GRANPACK_TEST_DELAY_MARK records the pause (SLURM job id) and makes it happen once.
if [ -n "${GRANPACK_TEST_DELAY_OUTPUT:-}" ] && [[ " ${sealed[*]} " == *" $GRANPACK_TEST_DELAY_OUTPUT "* ]] \
   && [ ! -e "$GRANPACK_TEST_DELAY_MARK" ]; then
  echo "${SLURM_JOB_ID:-local} started" > "$GRANPACK_TEST_DELAY_MARK"
  sleep "$GRANPACK_TEST_DELAY_SECONDS"
  echo "${SLURM_JOB_ID:-local} finished" >> "$GRANPACK_TEST_DELAY_MARK"
fi
if [ $status -ne 0 ] && [ -z "$allow" ]; then
  echo "job.sh: command failed with status $status: $*" >&2
  exit $status
fi
if [ -n "$allow" ]; then
  temp_beside "$allow"
  "$here/status_json.py" "$status" "$tmp_err" >> "$tmp"
  mv -- "$tmp" "$allow"
fi

[ -z "$stdout" ] || mv -- "$tmp_out" "$stdout"
if [ -n "$timing" ] && [ ! -f "$timing" ]; then
  [ $status -ne 0 ] || { echo "job.sh: the command wrote no timing record $timing" >&2; exit 1; }
  temp_beside "$timing"; printf '{}\n' >> "$tmp"; mv -- "$tmp" "$timing"
fi
[ -z "$rusage" ] || [ -e "$rusage" ] || { echo "job.sh: GNU time wrote no record" >&2; exit 1; }
if [ -n "$seal" ]; then
  present=()
  for f in "${sealed[@]}"; do
    # After an allowed failure the command's own outputs may not exist: seal what does.
    if [ -e "$f" ] || [ -z "$allow" ]; then present+=("$f"); fi
  done
  refuse_odd "$seal"
  sums_seal "$seal" "${present[@]}"
fi
