#pragma once
// Aligning a learned 2-D embedding to ground-truth map positions: a similarity transform
// (scale, rotation, optional reflection, translation), initialised in closed form by Umeyama
// and refined with Ceres under a robust loss so a few misplaced points don't drag the map.
#include <array>
#include <string>

#include "o4a/core/point_table.h"

namespace o4a::analysis {

struct AlignmentOptions {
  bool allow_reflection = true;
  double robust_scale_m = 0.5;  // Cauchy loss knee, metres
  int max_iterations = 100;
  bool IsValid(std::string* why) const;
};

struct Similarity2 {
  double scale = 1.0;
  double rotation_rad = 0.0;
  bool reflect = false;  // mirror the first coordinate before rotating
  std::array<double, 2> translation{0.0, 0.0};
  std::array<double, 2> Apply(double x, double y) const;
};

struct AlignmentResult {
  Similarity2 transform;
  PointTable aligned;   // the embedding in map coordinates
  double rmse_m = 0.0;  // over all points
  double median_error_m = 0.0;
  double diameter_m = 0.0;       // bounding-box diagonal of the ground truth
  double rmse_normalised = 0.0;  // rmse_m / diameter_m
  std::string BriefReport() const;
};

// `embedding` and `truth` are n × 2 with matching rows.
AlignmentResult AlignToMap(const PointTable& embedding, const PointTable& truth,
                           const AlignmentOptions& options);

}  // namespace o4a::analysis
