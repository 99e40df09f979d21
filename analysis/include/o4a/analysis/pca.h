#pragma once
// Principal component analysis of a point table (the paper's Fig. 4 renders the 2-D PCA of
// the geodesic regressor's code g(x)).
#include <vector>

#include "o4a/core/point_table.h"

namespace o4a::analysis {

struct PcaResult {
  PointTable projected;                 // rows × components
  std::vector<double> explained_ratio;  // variance share of each component
};

PcaResult Pca(const PointTable& points, int components);

}  // namespace o4a::analysis
