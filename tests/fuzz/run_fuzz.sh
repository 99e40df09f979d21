#!/usr/bin/env bash
# Builds the fuzz targets (clang 14, -DO4A_FUZZ=ON, a build folder of their own) and runs them.
#   run_fuzz.sh build SOURCE_DIR FUZZ_BUILD_DIR           configure + build, write the seed corpora
#   run_fuzz.sh run FUZZ_BUILD_DIR TARGET                  fuzz one target
#   run_fuzz.sh all SOURCE_DIR FUZZ_BUILD_DIR              build, then fuzz every target, one line each
# How long: 2,000 inputs per target from the seeds alone with a fixed seed (./run test; O4A_FUZZ_SHORT_RUNS;
# about 2-20 s each), or O4A_FUZZ_SECONDS per
# target, or O4A_FUZZ_RUNS executions (the long run of `./run bench fuzz`: 1000000); these two grow each
# target's corpus in FUZZ_BUILD_DIR/corpus/TARGET across runs. An input that crashes, leaks, overruns
# the memory limit or hangs (25 s) is saved under FUZZ_BUILD_DIR/findings/ and the run fails.
# Reproduce one with FUZZ_BUILD_DIR/tests/fuzz/TARGET FILE (and the *SAN_OPTIONS of run() below).
set -euo pipefail
HERE=$(cd "$(dirname "$0")" && pwd)

TARGETS=(map_yaml_fuzz dataset_fuzz embeddings_fuzz graph_h5_fuzz graphml_fuzz point_table_fuzz config_fuzz
         bundle_fuzz one4all_import_fuzz)

build() {
  local source=$1 build=$2 launcher=()
  command -v clang++-14 >/dev/null || { echo "clang++-14 is not installed (./run installs it)" >&2; exit 1; }
  command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
  if [ ! -f "$build/build.ninja" ]; then
    CC=clang-14 CXX=clang++-14 cmake -S "$source" -B "$build" -G Ninja -DO4A_FUZZ=ON \
      -DCMAKE_BUILD_TYPE=RelWithDebInfo "${launcher[@]}" >/dev/null
  fi
  cmake --build "$build" -j "${O4A_FUZZ_JOBS:-2}"
  rm -rf "$build/seeds"
  "$build/tests/fuzz/o4a_fuzz_seeds" "$build/seeds"
}

# Prints "TARGET executions exec/s crashes" and fails when libFuzzer found something.
run() {
  local build=$1 target=$2
  local corpus=$build/corpus/$target findings=$build/findings log=$build/logs/$target.log
  local limit=(-max_total_time="${O4A_FUZZ_SECONDS:-20}")
  if [ -n "${O4A_FUZZ_RUNS:-}" ]; then
    limit=(-runs="$O4A_FUZZ_RUNS")
  elif [ -z "${O4A_FUZZ_SECONDS:-}" ]; then
    # The short run of ./run test: from the seeds alone, with a fixed seed, and HDF5 files made by
    # edits only, so that it tests o4a's readers rather than HDF5's parser, whose own crashes on
    # corrupt files (BENCHMARKS.md, "Fuzzing") byte-level mutation reaches within seconds.
    # A fixed count of inputs rather than a time, so that the run is the same on every machine:
    # what passes here passes in CI (a time limit had reached a new input on a faster run).
    corpus=$build/corpus-short/$target
    rm -rf "$corpus"
    limit=(-runs="${O4A_FUZZ_SHORT_RUNS:-2000}" -seed=1)
    export O4A_FUZZ_HDF5_RAW=0
  fi
  # The targets' scratch files, in a folder of this run (in memory where /dev/shm is): a crash skips
  # their own clean-up.
  local scratch=$build/tmp/$target
  [ -d /dev/shm ] && [ -w /dev/shm ] && scratch=/dev/shm/o4a_fuzz_${target}_$$
  rm -rf "$scratch"
  mkdir -p "$corpus" "$findings" "$build/logs" "$scratch"
  local status=0
  # -timeout: one input running 25 s is a hang (the slowest take ~1 s on a loaded machine). Leak
  # detection stays on, but for HDF5's own leaks on corrupt files (lsan_suppressions.txt).
  # allocator_may_return_null: HDF5 asks malloc for sizes read from a corrupt header (953 GB seen) and
  # handles the NULL it gets outside ASan; o4a's own allocations above 2 GB still count as findings.
  # malloc_context_size, quarantine_size_mb: allocation-heavy targets (yaml-cpp's nodes in config_fuzz)
  # spent half their time recording 30-frame allocation stacks and faulting in a 256 MB quarantine, and
  # slowed from 585 to 94 inputs a second; 5 frames and 32 MB keep them at 550-700. Every overflow is
  # still caught; replay a finding without these for the full allocation stack.
  UBSAN_OPTIONS=print_stacktrace=1 LSAN_OPTIONS=suppressions=$HERE/lsan_suppressions.txt \
    ASAN_OPTIONS=${O4A_FUZZ_ASAN_OPTIONS:-allocator_may_return_null=1:malloc_context_size=5:quarantine_size_mb=32} \
    TMPDIR=$scratch \
    "$build/tests/fuzz/$target" "${limit[@]}" -timeout=25 -rss_limit_mb=2048 \
    -print_final_stats=1 -artifact_prefix="$findings/$target-" "$corpus" "$build/seeds/$target" >"$log" 2>&1 ||
    status=$?
  rm -rf "$scratch"
  local runs rate
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -1)
  if [ "$status" -ne 0 ]; then
    echo "$target ${runs:-?} ${rate:-?} 1"
    grep -E "ERROR|SUMMARY|what\(\)" "$log" | head -5 >&2
    echo "$target: a finding, saved in $findings/ (log: $log)" >&2
    return 1
  fi
  echo "$target $runs $rate 0"
}

cmd=${1:-}
case "$cmd" in
  build) build "$2" "$3" ;;
  run) run "$2" "$3" ;;
  all)
    build "$2" "$3" >/dev/null
    echo "target executions exec/s crashes"
    failed=0
    for t in "${TARGETS[@]}"; do run "$3" "$t" || failed=1; done
    exit $failed
    ;;
  targets) echo "${TARGETS[@]}" ;;
  *)
    sed -n '2,10p' "$0" | sed 's/^# \{0,1\}//' >&2
    exit 2
    ;;
esac
