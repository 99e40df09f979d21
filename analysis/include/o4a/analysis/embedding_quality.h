#pragma once
// How faithfully a low-dimensional embedding Y keeps the structure of X (rows match):
// trustworthiness and continuity (Venna & Kaski, the definition scikit-learn uses),
// Procrustes disparity (SciPy's definition) and the rank correlation of pairwise distances.
#include <cstdint>

#include "o4a/core/point_table.h"

namespace o4a::analysis {

// 1 = every k-neighbour in Y is a k-neighbour in X. Exact (O(N² log N)) up to
// `max_queries` points, else averaged over that many random query points.
double Trustworthiness(const PointTable& x, const PointTable& y, int k, std::int64_t max_queries = 5000,
                       std::uint64_t seed = 1);
// Trustworthiness with the roles swapped: are X's neighbours kept in Y?
inline double Continuity(const PointTable& x, const PointTable& y, int k, std::int64_t max_queries = 5000,
                         std::uint64_t seed = 1) {
  return Trustworthiness(y, x, k, max_queries, seed);
}
// Both centred and scaled to unit Frobenius norm, Y rotated (reflections allowed) and
// scaled onto X: the remaining sum of squares, in [0, 1]. Needs equal column counts.
double ProcrustesDisparity(const PointTable& x, const PointTable& y);
// Spearman ρ between ‖x_i − x_j‖ and ‖y_i − y_j‖ over `pairs` random pairs.
double DistanceSpearman(const PointTable& x, const PointTable& y, std::int64_t pairs = 200000,
                        std::uint64_t seed = 1);
// The rows of `table` listed in `rows`, in that order.
PointTable SelectRows(const PointTable& table, const std::vector<std::int32_t>& rows);

}  // namespace o4a::analysis
