#include "placement_refinement.h"

#include <ceres/ceres.h>

#include <array>
#include <cmath>

#include "o4a/core/pose.h"

namespace o4a::learn {

namespace {

// b's pose seen from a against the measured motion, in sigmas.
struct RelativePoseResidual {
  Motion measured;
  double inv_sigma_m, inv_sigma_rad;
  template <typename T>
  bool operator()(const T* a, const T* b, T* r) const {
    using std::atan2, std::cos, std::sin;
    const T dx = b[0] - a[0], dy = b[1] - a[1];
    const T c = cos(a[2]), s = sin(a[2]);
    const T turn = b[2] - a[2] - T(measured.theta);
    r[0] = (c * dx + s * dy - T(measured.x)) * T(inv_sigma_m);
    r[1] = (-s * dx + c * dy - T(measured.y)) * T(inv_sigma_m);
    r[2] = atan2(sin(turn), cos(turn)) * T(inv_sigma_rad);
    return true;
  }
};

}  // namespace

void RefinePlacement(const std::vector<RelativeMotion>& motions, int fixed,
                     const PlacementRefinementOptions& o, std::vector<Motion>* poses) {
  std::vector<std::array<double, 3>> p(poses->size());
  for (size_t t = 0; t < p.size(); ++t) p[t] = {(*poses)[t].x, (*poses)[t].y, (*poses)[t].theta};
  ceres::Problem problem;
  for (const auto& m : motions) {
    auto* cost = new ceres::AutoDiffCostFunction<RelativePoseResidual, 3, 3, 3>(
        new RelativePoseResidual{m.b_in_a, 1.0 / o.sigma_m, 1.0 / o.sigma_rad});
    problem.AddResidualBlock(cost, m.robust ? new ceres::CauchyLoss(o.loss_scale) : nullptr, p[m.a].data(),
                             p[m.b].data());
  }
  if (!problem.HasParameterBlock(p[fixed].data())) return;
  problem.SetParameterBlockConstant(p[fixed].data());
  ceres::Solver::Options solver;
  solver.max_num_iterations = o.max_iterations;
  solver.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
  solver.num_threads = 1;
  ceres::Solver::Summary summary;
  ceres::Solve(solver, &problem, &summary);
  for (size_t t = 0; t < p.size(); ++t)
    if (problem.HasParameterBlock(p[t].data())) (*poses)[t] = {p[t][0], p[t][1], WrapAngle(p[t][2])};
}

}  // namespace o4a::learn
