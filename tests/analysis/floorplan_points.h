#pragma once
// The benchmark "floor plan" point sets of shared/bench_data/gen_floorplan.py, ported
// bit-exactly (same SplitMix64 counter stream): a 20 m × 10 m floor with two rectangular
// holes, sampled uniformly by rejection, optionally lifted to 10-D by y = tanh(A u + b).
// Used by the cross-checks against scikit-learn and GUDHI and by the benchmarks.
#include <cmath>
#include <cstdint>

#include "o4a/core/point_table.h"

namespace o4a::test {

inline double SplitMixUniform(std::uint64_t seed, std::uint64_t k) {
  std::uint64_t z = seed + (k + 1) * 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  z = z ^ (z >> 31);
  return static_cast<double>(z >> 11) * 0x1.0p-53;
}

struct FloorHole {
  double x0, x1, y0, y1;
};
constexpr FloorHole kFloorHoles[2] = {{4.0, 8.0, 3.0, 7.0}, {12.0, 17.0, 4.0, 7.0}};

// The first n accepted points, (n, 2) in metres.
inline PointTable FloorPlanPoints(std::int64_t n) {
  constexpr std::uint64_t kSeedPoints = 20240601;
  PointTable t;
  t.rows = n;
  t.cols = 2;
  t.values.reserve(static_cast<std::size_t>(2 * n));
  for (std::uint64_t j = 0; static_cast<std::int64_t>(t.values.size()) < 2 * n; ++j) {
    const double x = 20.0 * SplitMixUniform(kSeedPoints, 2 * j),
                 y = 10.0 * SplitMixUniform(kSeedPoints, 2 * j + 1);
    bool inside = false;
    for (const auto& h : kFloorHoles) inside |= x >= h.x0 && x <= h.x1 && y >= h.y0 && y <= h.y1;
    if (inside) continue;
    t.values.push_back(x);
    t.values.push_back(y);
  }
  return t;
}

// The 10-D lift of the 2-D points (A_SCALE 1, B_SCALE 0.5, map seed 777).
inline PointTable LiftFloorPlan(const PointTable& p) {
  constexpr std::uint64_t kSeedMap = 777;
  double a[10][2], b[10];
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 2; ++j) a[i][j] = 2.0 * SplitMixUniform(kSeedMap, 2 * i + j) - 1.0;
  for (int i = 0; i < 10; ++i) b[i] = (2.0 * SplitMixUniform(kSeedMap, 20 + i) - 1.0) * 0.5;
  PointTable t;
  t.rows = p.rows;
  t.cols = 10;
  t.values.resize(static_cast<std::size_t>(p.rows) * 10);
  for (std::int64_t r = 0; r < p.rows; ++r) {
    const double u0 = (p.at(r, 0) - 10.0) / 10.0, u1 = (p.at(r, 1) - 5.0) / 10.0;
    for (int i = 0; i < 10; ++i) t.values[r * 10 + i] = std::tanh(a[i][0] * u0 + a[i][1] * u1 + b[i]);
  }
  return t;
}

}  // namespace o4a::test
