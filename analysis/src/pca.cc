#include "o4a/analysis/pca.h"

#include <Eigen/Dense>

#include "o4a/core/errors.h"

namespace o4a::analysis {

PcaResult Pca(const PointTable& points, int components) {
  if (components < 1 || components > points.cols)
    throw InputError("pca", "components",
                     "asked for " + std::to_string(components) + " components of " +
                         std::to_string(points.cols) + "-D points");
  if (points.rows < 2) throw InputError("pca", "rows", "needs at least 2 points");
  using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  RowMatrix x = Eigen::Map<const RowMatrix>(points.values.data(), points.rows, points.cols);
  x.rowwise() -= x.colwise().mean();
  const Eigen::MatrixXd cov = (x.transpose() * x) / static_cast<double>(points.rows - 1);
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(cov);
  const Eigen::MatrixXd axes = es.eigenvectors().rowwise().reverse().leftCols(components);
  const Eigen::VectorXd values = es.eigenvalues().reverse();
  PcaResult out;
  RowMatrix y = x * axes;
  out.projected.rows = points.rows;
  out.projected.cols = components;
  out.projected.values.assign(y.data(), y.data() + y.size());
  const double total = values.sum();
  for (int c = 0; c < components; ++c) out.explained_ratio.push_back(total > 0 ? values(c) / total : 0.0);
  return out;
}

}  // namespace o4a::analysis
