#include "o4a/analysis/alignment.h"

#include <ceres/ceres.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <sstream>

#include "o4a/core/errors.h"
#include "o4a/core/statistics.h"

namespace o4a::analysis {
namespace {

// Residual of one point under (log scale, angle, tx, ty) with a fixed reflection.
struct PointResidual {
  double ex, ey, gx, gy;
  template <typename T>
  bool operator()(const T* p, T* r) const {
    const T s = exp(p[0]);
    const T c = cos(p[1]), n = sin(p[1]);
    r[0] = s * (c * T(ex) - n * T(ey)) + p[2] - T(gx);
    r[1] = s * (n * T(ex) + c * T(ey)) + p[3] - T(gy);
    return true;
  }
};

using Matrix2Xd = Eigen::MatrixXd;  // 2 × n (dynamic: GCC 12 misreports the fixed-size Umeyama)

Matrix2Xd Columns(const PointTable& t, bool mirror) {
  Matrix2Xd m(2, t.rows);
  for (std::int64_t i = 0; i < t.rows; ++i) m.col(i) << (mirror ? -t.at(i, 0) : t.at(i, 0)), t.at(i, 1);
  return m;
}

double Rms(const Matrix2Xd& a, const Matrix2Xd& b) { return std::sqrt((a - b).squaredNorm() / a.cols()); }

// Umeyama's closed form, refitted a few times on the points it already explains (error ≤
// 2.5 × the median), so that gross outliers do not decide the starting point.
Eigen::MatrixXd TrimmedUmeyama(const Matrix2Xd& src, const Matrix2Xd& dst) {
  Eigen::MatrixXd t = Eigen::umeyama(src, dst, true);
  for (int round = 0; round < 5; ++round) {
    const Eigen::VectorXd err =
        ((t.block(0, 0, 2, 2) * src).colwise() + t.block(0, 2, 2, 1).col(0) - dst).colwise().norm();
    std::vector<double> e(err.data(), err.data() + err.size());
    const double cut = 2.5 * Quantile(e, 0.5) + 1e-12;
    std::vector<Eigen::Index> keep;
    for (Eigen::Index i = 0; i < err.size(); ++i)
      if (err(i) <= cut) keep.push_back(i);
    if (keep.size() < 3 || keep.size() == static_cast<std::size_t>(src.cols())) break;
    Matrix2Xd s(2, keep.size()), d(2, keep.size());
    for (std::size_t k = 0; k < keep.size(); ++k) {
      s.col(k) = src.col(keep[k]);
      d.col(k) = dst.col(keep[k]);
    }
    t = Eigen::umeyama(s, d, true);
  }
  return t;
}

}  // namespace

bool AlignmentOptions::IsValid(std::string* why) const {
  if (robust_scale_m <= 0 || max_iterations < 1) {
    if (why) *why = "robust_scale_m and max_iterations must be positive";
    return false;
  }
  return true;
}

std::array<double, 2> Similarity2::Apply(double x, double y) const {
  if (reflect) x = -x;
  const double c = std::cos(rotation_rad), s = std::sin(rotation_rad);
  return {scale * (c * x - s * y) + translation[0], scale * (s * x + c * y) + translation[1]};
}

std::string AlignmentResult::BriefReport() const {
  std::ostringstream s;
  s.precision(4);
  s << "alignment: scale " << transform.scale << ", rotation " << transform.rotation_rad * 180.0 / M_PI
    << " deg" << (transform.reflect ? ", reflected" : "") << "; RMSE " << rmse_m << " m ("
    << 100.0 * rmse_normalised << " % of the " << diameter_m << " m diameter), median error "
    << median_error_m << " m";
  return s.str();
}

AlignmentResult AlignToMap(const PointTable& embedding, const PointTable& truth,
                           const AlignmentOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) throw InputError("alignment options", "", why);
  if (embedding.cols != 2 || truth.cols != 2)
    throw InputError("alignment", "cols", "needs 2-D embedding and 2-D ground truth");
  if (embedding.rows != truth.rows)
    throw InputError("alignment", "rows",
                     "embedding has " + std::to_string(embedding.rows) + " points, ground truth " +
                         std::to_string(truth.rows));
  if (embedding.rows < 3) throw InputError("alignment", "rows", "needs at least 3 points");
  const Matrix2Xd dst = Columns(truth, false);

  AlignmentResult best;
  double best_rms = 0.0, best_median = std::numeric_limits<double>::infinity();
  for (bool mirror : {false, true}) {
    if (mirror && !options.allow_reflection) continue;
    const Matrix2Xd src = Columns(embedding, mirror);
    const Eigen::MatrixXd t = TrimmedUmeyama(src, dst);
    const double scale = std::sqrt(std::abs(t.block<2, 2>(0, 0).determinant()));
    double p[4] = {std::log(std::max(scale, 1e-12)), std::atan2(t(1, 0), t(0, 0)), t(0, 2), t(1, 2)};
    ceres::Problem problem;
    for (std::int64_t i = 0; i < src.cols(); ++i)
      problem.AddResidualBlock(new ceres::AutoDiffCostFunction<PointResidual, 2, 4>(
                                   new PointResidual{src(0, i), src(1, i), dst(0, i), dst(1, i)}),
                               new ceres::CauchyLoss(options.robust_scale_m), p);
    // A redescending loss can shrink a poor fit towards a point; keep the scale within a factor
    // of two of the closed-form one.
    problem.SetParameterLowerBound(p, 0, p[0] - std::log(2.0));
    problem.SetParameterUpperBound(p, 0, p[0] + std::log(2.0));
    ceres::Solver::Options solver;
    solver.max_num_iterations = options.max_iterations;
    solver.linear_solver_type = ceres::DENSE_QR;
    solver.num_threads = 1;
    ceres::Solver::Summary summary;
    ceres::Solve(solver, &problem, &summary);
    Similarity2 tr{std::exp(p[0]), p[1], mirror, {p[2], p[3]}};
    Matrix2Xd mapped(2, src.cols());
    for (std::int64_t i = 0; i < src.cols(); ++i) {
      const auto q = tr.Apply(embedding.at(i, 0), embedding.at(i, 1));
      mapped.col(i) << q[0], q[1];
    }
    const Eigen::VectorXd err = (mapped - dst).colwise().norm();
    const double median = Quantile(std::vector<double>(err.data(), err.data() + err.size()), 0.5);
    if (median < best_median) {
      best_median = median;
      best_rms = Rms(mapped, dst);
      best.transform = tr;
      best.aligned.rows = embedding.rows;
      best.aligned.cols = 2;
      best.aligned.values.assign(mapped.data(), mapped.data() + mapped.size());
    }
  }
  best.rmse_m = best_rms;
  std::vector<double> errors(static_cast<std::size_t>(truth.rows));
  for (std::int64_t i = 0; i < truth.rows; ++i)
    errors[i] = std::hypot(best.aligned.at(i, 0) - truth.at(i, 0), best.aligned.at(i, 1) - truth.at(i, 1));
  best.median_error_m = Quantile(errors, 0.5);
  const Eigen::VectorXd lo = dst.rowwise().minCoeff(), hi = dst.rowwise().maxCoeff();
  best.diameter_m = (hi - lo).norm();
  best.rmse_normalised = best.diameter_m > 0 ? best.rmse_m / best.diameter_m : 0.0;
  return best;
}

}  // namespace o4a::analysis
