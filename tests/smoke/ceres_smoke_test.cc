// Ceres is found and linked: fit y = exp(m x + c) to exact samples.
#include <ceres/ceres.h>
#include <gtest/gtest.h>

#include <cmath>

namespace {
struct Residual {
  double x, y;
  template <typename T>
  bool operator()(const T* m, const T* c, T* r) const {
    r[0] = T(y) - ceres::exp(m[0] * T(x) + c[0]);
    return true;
  }
};

TEST(CeresSmoke, RecoversExponentialFit) {
  double m = 0.0, c = 0.0;
  ceres::Problem problem;
  for (int i = 0; i < 20; ++i) {
    const double x = i * 0.1;
    problem.AddResidualBlock(
        new ceres::AutoDiffCostFunction<Residual, 1, 1, 1>(new Residual{x, std::exp(0.3 * x + 0.1)}), nullptr,
        &m, &c);
  }
  ceres::Solver::Options options;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  EXPECT_NEAR(m, 0.3, 1e-6);
  EXPECT_NEAR(c, 0.1, 1e-6);
}
}  // namespace
