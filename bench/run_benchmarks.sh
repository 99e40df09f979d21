#!/usr/bin/env bash
# Runs the benchmarks behind BENCHMARKS.md. Usage: bench/run_benchmarks.sh BUILD_DIR [fuzz]
# With `fuzz`: only the long fuzzing run instead, every target of tests/fuzz to O4A_FUZZ_RUNS
# executions (default 1,000,000) in BUILD_DIR-fuzz, one line each (target, executions, exec/s, crashes).
# HDF5 inputs are edits of well-formed files (O4A_FUZZ_HDF5_RAW=0, the run BENCHMARKS.md reports);
# O4A_FUZZ_HDF5_RAW=1 adds files given byte for byte, which reach HDF5's own parser (BENCHMARKS.md).
set -euo pipefail
BUILD=${1:-build}
ROOT=$(cd "$(dirname "$0")/.." && pwd)
if [ "${2:-}" = fuzz ]; then
  O4A_FUZZ_HDF5_RAW=${O4A_FUZZ_HDF5_RAW:-0} O4A_FUZZ_RUNS=${O4A_FUZZ_RUNS:-1000000} exec "$ROOT/tests/fuzz/run_fuzz.sh" all "$ROOT" "$BUILD-fuzz"
fi
OUT=${O4A_BENCH_OUT:-$BUILD/bench_out}
mkdir -p "$OUT"

echo "== simulator micro-benchmarks (one thread, medians of 5 repetitions)"
"$BUILD/bench/o4a_sim_bench" --benchmark_repetitions=5 --benchmark_report_aggregates_only=true \
  --benchmark_min_time=0.5

echo "== f and p+ heads: Models path vs libtorch (one thread, medians of 3)"
"$BUILD/bench/o4a_heads_bench" --benchmark_repetitions=3 --benchmark_report_aggregates_only=true \
  --benchmark_min_time=0.2

echo "== navigation: one O4A decision (|B| = 500 / 1,000) and a whole step with the backbone (one thread, medians of 5)"
"$BUILD/bench/o4a_navigator_bench" --benchmark_repetitions=5 --benchmark_report_aggregates_only=true \
  --benchmark_min_time=0.3

echo "== training: one step of each stage by phase, and the CPU's matmul / conv peak (all cores, medians of 3)"
"$BUILD/bench/o4a_training_step_bench" --benchmark_repetitions=3 --benchmark_report_aggregates_only=true \
  --benchmark_min_time=0.5

echo "== collection: 100,000 frames (200 trajectories x 500 steps, 64x64) to HDF5, all cores"
start=$(date +%s%N)
"$BUILD/o4a" collect --map apartment --trajectories 200 --steps 500 --image-size 64 --seed 1 \
  --out "$OUT/collect_100k.h5" 2>/dev/null
end=$(date +%s%N)
echo "collect_100k_ms $(( (end - start) / 1000000 ))"
ls -la "$OUT/collect_100k.h5"
rm -f "$OUT/collect_100k.h5"

echo "== analysis: Isomap vs scikit-learn, alpha persistence vs GUDHI (floor-plan point sets)"
/usr/bin/python3 "$ROOT/bench/analysis_vs_peers.py" "$BUILD" "$OUT/analysis"

if [ -x "$BUILD/ros/o4a_navigator_node" ]; then
  echo "== ROS: what the loop adds to a decision (sensor callback to cmd_vel vs Navigator::Act, 300 decisions)"
  "$ROOT/bench/ros_latency.sh" "$BUILD" "$OUT/ros_latency" 300
fi
