#!/usr/bin/env bash
# Builds the unit tests (GoogleTest binaries) with AddressSanitizer + UndefinedBehaviorSanitizer
# (-DO4A_SANITIZE=ON, gcc, in a build folder of their own) and runs them: a sanitizer report or a
# failing test fails the run. Usage: run_sanitized.sh SOURCE_DIR BUILD_DIR [BINARY…]
# Default binaries: the unit tests that do not link libtorch (see README, "Fuzzing and sanitizers").
set -euo pipefail
SOURCE=$1
BUILD=$2
shift 2
BINARIES=("$@")
[ ${#BINARIES[@]} -gt 0 ] || BINARIES=(o4a_core_tests o4a_sim_tests o4a_analysis_tests o4a_viz_tests o4a_smoke_tests)

launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
if [ ! -f "$BUILD/build.ninja" ]; then
  cmake -S "$SOURCE" -B "$BUILD" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DO4A_SANITIZE=ON \
    -DO4A_BUILD_BENCH=OFF -DO4A_BUILD_ROS=OFF -DO4A_TEST_FUZZ=OFF "${launcher[@]}"
fi
cmake --build "$BUILD" -j "${O4A_SANITIZE_JOBS:-2}" --target "${BINARIES[@]}"

export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:strict_string_checks=1:detect_stack_use_after_return=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
# HDF5's own leaks on the corrupt files the flip tests make (the fuzz targets' suppressions, which say why).
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$SOURCE/tests/fuzz/lsan_suppressions.txt}
export O4A_TEST_TMP=$BUILD/test_tmp
failed=()
for b in "${BINARIES[@]}"; do
  echo "== $b (ASan + UBSan)"
  "$BUILD/tests/$b" --gtest_brief=1 || failed+=("$b")
done
if [ ${#failed[@]} -gt 0 ]; then
  echo "failed under the sanitizers: ${failed[*]}" >&2
  exit 1
fi
echo "every binary passed under ASan + UBSan: ${BINARIES[*]}"
