// Eigen is found: a symmetric eigen-decomposition with known eigenvalues.
#include <gtest/gtest.h>

#include <Eigen/Dense>

namespace {
TEST(EigenSmoke, SymmetricEigenvalues) {
  Eigen::Matrix2d m;
  m << 2, 1, 1, 2;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(m);
  EXPECT_NEAR(es.eigenvalues()(0), 1.0, 1e-12);
  EXPECT_NEAR(es.eigenvalues()(1), 3.0, 1e-12);
}
}  // namespace
