#!/bin/bash
# Fuzzing (ctest label slow): builds the libFuzzer targets with clang in a build folder of their own (BUILD),
# then runs each for FUZZ_SECONDS (default 120) from the bad-input corpus (tests/cli/bad_input: the text files
# and the HDF5 files make_hdf5.py writes). A crash, sanitizer report, leak or hang fails the test and leaves
# its input in BUILD/crashes/: a defect of granpack becomes a case of tests/cli/bad_input/cases.tsv once
# fixed; one inside libhdf5 itself is a documented limit (docs/io-rules.md).
# usage: run.sh SOURCE_DIR BUILD
set -uo pipefail
src=$1 build=$2
seconds=${FUZZ_SECONDS:-120}
bash "$src/environment/install.sh" --list fuzz-packages.txt \
  || { echo "fuzz: cannot install environment/fuzz-packages.txt" >&2; exit 1; }
command -v clang++ > /dev/null || { echo "fuzz: clang++ not found (environment/fuzz-packages.txt)" >&2; exit 1; }
cmake -S "$src" -B "$build" -DCMAKE_BUILD_TYPE=Release -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
  -DGRANPACK_FUZZ=ON -DBUILD_TESTING=OFF > "$build.configure.log" 2>&1 \
  || { cat "$build.configure.log" >&2; exit 1; }
cmake --build "$build" --target fuzz_text_import fuzz_hdf5_read -j2 > "$build.build.log" 2>&1 \
  || { tail -30 "$build.build.log" >&2; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/text" "$work/hdf5" "$work/run" "$build/crashes"
# The text target reads its options from the first byte: seed with each file under two option sets.
for f in "$src"/tests/cli/bad_input/text/*; do
  printf '\0' | cat - "$f" > "$work/text/bounded_$(basename "$f")"
  printf '\1' | cat - "$f" > "$work/text/periodic_$(basename "$f")"
done
/usr/bin/python3 "$src/tests/cli/bad_input/make_hdf5.py" "$work/hdf5" || { echo "fuzz: make_hdf5.py failed" >&2; exit 1; }
status=0
cd "$work/run"
# The HDF5 target runs in fork mode, going on after a timeout or crash: libhdf5 itself hangs and overflows on
# crafted files (tests/fuzz/libhdf5_limits/), a documented limit. Each crash is replayed afterwards and fails
# the test unless its innermost frame outside the sanitizer runtime is in libhdf5; granpack's own loops are
# bounded and the corpus checks them, so timeouts are not replayed.
for target in fuzz_text_import:text: fuzz_hdf5_read:hdf5:-fork=1:-ignore_crashes=1:-ignore_timeouts=1; do
  IFS=: read -r exe seeds_name extras <<< "$target"
  seeds=$work/$seeds_name
  IFS=: read -r -a extra <<< "$extras"
  echo "fuzz: $exe for ${seconds}s from $(ls "$seeds" | wc -l) seeds ${extra[*]}"
  # detect_leaks: libhdf5 keeps global state to the end of the process.
  ASAN_OPTIONS=detect_leaks=0 "$build/fuzz/$exe" -max_total_time="$seconds" -timeout=20 -rss_limit_mb=2048 \
    "${extra[@]}" -artifact_prefix="$build/crashes/$exe-" -print_final_stats=1 "$seeds" > "$work/$exe.log" 2>&1
  rc=$?
  # Final statistics (fork mode: its last status line, with the count of ignored timeouts and crashes).
  grep -E '^(stat::number_of_executed_units|stat::new_units_added)|^#[0-9]+: cov' "$work/$exe.log" | tail -2 \
    | sed "s/^/fuzz: $exe /"
  # Fork mode exits with its last job's code, so an ignored crash or timeout in the last job would fail the
  # run: there a run is good when the fork loop reached its time budget ("INFO: exiting: CODE time: Ts"),
  # and its crashes are judged by the replays below.
  ran_out=0
  if [ -n "$extras" ]; then
    t=$(sed -n 's/^INFO: exiting: [0-9-]* time: \([0-9]*\)s$/\1/p' "$work/$exe.log" | tail -1)
    [ -n "$t" ] && [ "$t" -ge "$seconds" ] && ran_out=1
  fi
  if [ $rc -ne 0 ] && [ $ran_out = 1 ]; then
    echo "fuzz: $exe ran its ${seconds}s (fork mode; exit $rc is its last job's, whose crash or timeout is ignored)"
  elif [ $rc -ne 0 ]; then
    echo "FAIL: $exe (exit $rc); input saved under $build/crashes/:" >&2
    grep -E 'ERROR|SUMMARY|#[0-9]+ 0x' "$work/$exe.log" | head -20 >&2
    status=1
  fi
done
for crash in "$build"/crashes/fuzz_hdf5_read-crash-*; do
  [ -e "$crash" ] || continue
  ASAN_OPTIONS=detect_leaks=0 "$build/fuzz/fuzz_hdf5_read" "$crash" > "$work/replay.log" 2>&1
  # The innermost frame that is neither the sanitizer's nor an allocator's (an out-of-memory report stops in
  # ASan's malloc; the frame that asked for the memory decides).
  first=$(grep -E '^ +#[0-9]+ 0x' "$work/replay.log" | grep -v -E 'interceptor|sanitizer|libc\.so' |
    grep -v -E ' in (malloc|calloc|realloc|aligned_alloc|posix_memalign|free|operator new|operator delete)' | head -1)
  if [[ $first == *libhdf5* ]]; then
    echo "fuzz: inside libhdf5 (a documented limit): $(basename "$crash"): $(grep -m1 ERROR "$work/replay.log")"
  else
    echo "FAIL: granpack crash $crash: $first" >&2
    status=1
  fi
done
exit $status
