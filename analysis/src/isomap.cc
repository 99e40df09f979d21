#include "o4a/analysis/isomap.h"

#include <Spectra/SymEigsSolver.h>

#include <Eigen/Dense>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>
#include <sstream>

#include "o4a/core/errors.h"
#include "o4a/core/rng.h"
#include "o4a/core/shuffle.h"

namespace o4a::analysis {
namespace {

// y = B x with B = -1/2 J D² J, J = I - 11ᵀ/n, D² given as float rows: centring is applied
// to the vector on both sides so the kernel itself is never stored.
class CenteredKernelOp {
 public:
  using Scalar = double;
  explicit CenteredKernelOp(const Eigen::MatrixXf& d2) : d2_(d2) {}
  Eigen::Index rows() const { return d2_.rows(); }
  Eigen::Index cols() const { return d2_.rows(); }
  void perform_op(const double* x_in, double* y_out) const {
    const Eigen::Index n = d2_.rows();
    Eigen::Map<const Eigen::VectorXd> x(x_in, n);
    const Eigen::VectorXf centred = (x.array() - x.mean()).cast<float>().matrix();
    Eigen::VectorXd u = (d2_ * centred).cast<double>();
    Eigen::Map<Eigen::VectorXd>(y_out, n) = -0.5 * (u.array() - u.mean()).matrix();
  }

 private:
  const Eigen::MatrixXf& d2_;
};

// Top `dims` eigenpairs of the centred kernel of the symmetric squared-distance matrix.
void TopEigen(const Eigen::MatrixXf& d2, int dims, Eigen::VectorXd* values, Eigen::MatrixXd* vectors) {
  const Eigen::Index n = d2.rows();
  if (n <= 200) {  // small: dense is simpler and exact
    Eigen::MatrixXd b = d2.cast<double>();
    const Eigen::VectorXd r = b.rowwise().mean();
    const double g = r.mean();
    b = -0.5 * ((b.colwise() - r).rowwise() - r.transpose());
    b.array() -= 0.5 * g;  // B = -1/2 (D² - r - rᵀ + g)
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(b);
    *values = es.eigenvalues().reverse().head(dims);
    *vectors = es.eigenvectors().rowwise().reverse().leftCols(dims);
    return;
  }
  CenteredKernelOp op(d2);
  const int ncv = static_cast<int>(std::min<Eigen::Index>(n, std::max(2 * dims + 1, 24)));
  Spectra::SymEigsSolver<CenteredKernelOp> solver(op, dims, ncv);
  solver.init();
  solver.compute(Spectra::SortRule::LargestAlge, 2000, 1e-10);
  if (solver.info() != Spectra::CompInfo::Successful)
    throw InputError("isomap", "", "the eigen-solver did not converge (degenerate distances?)");
  *values = solver.eigenvalues();
  *vectors = solver.eigenvectors();
}

std::vector<std::int32_t> LargestComponent(const NeighborGraph& graph, std::int32_t* count) {
  const auto label = graph.Components(count);
  std::vector<std::int64_t> size(static_cast<std::size_t>(*count), 0);
  for (auto l : label) ++size[l];
  const auto best = static_cast<std::int32_t>(std::max_element(size.begin(), size.end()) - size.begin());
  std::vector<std::int32_t> nodes;
  for (std::int32_t i = 0; i < graph.num_nodes; ++i)
    if (label[i] == best) nodes.push_back(i);
  return nodes;
}

}  // namespace

bool IsomapOptions::IsValid(std::string* why) const {
  auto fail = [&](const std::string& m) {
    if (why) *why = m;
    return false;
  };
  if (k < 1) return fail("k must be at least 1");
  if (dims < 1 || dims > 16) return fail("dims must be in [1, 16]");
  if (landmarks < -1) return fail("landmarks must be -1 (auto), 0 (all) or a count");
  if (landmarks > 0 && landmarks <= dims) return fail("landmarks must exceed dims");
  if (auto_landmarks <= dims || full_isomap_max < 1) return fail("automatic landmark settings too small");
  return true;
}

std::string IsomapResult::BriefReport() const {
  std::ostringstream s;
  s << "Isomap: " << nodes.size() << " nodes embedded in " << embedding.cols << "-D";
  if (landmarks_used < static_cast<int>(nodes.size())) s << " from " << landmarks_used << " landmarks";
  s << ", " << components << " component" << (components == 1 ? "" : "s");
  if (dropped > 0) s << " (largest kept, " << dropped << " nodes dropped)";
  s << ", eigenvalues";
  for (double v : eigenvalues) s << " " << v;
  s << ", " << seconds << " s";
  return s.str();
}

IsomapResult IsomapFromPoints(const PointTable& points, const IsomapOptions& options,
                              const ProgressCallback& progress) {
  std::string why;
  if (!options.IsValid(&why)) throw InputError("isomap options", "", why);
  return IsomapFromGraph(BuildKnnGraph(points, options.k), options, progress);
}

IsomapResult IsomapFromGraph(const NeighborGraph& full_graph, const IsomapOptions& options,
                             const ProgressCallback& progress) {
  std::string why;
  if (!options.IsValid(&why)) throw InputError("isomap options", "", why);
  const auto start = std::chrono::steady_clock::now();
  if (full_graph.num_nodes <= options.dims + 1)
    throw InputError("isomap", "",
                     "needs more than dims + 1 nodes, got " + std::to_string(full_graph.num_nodes));
  IsomapResult result;
  result.nodes = LargestComponent(full_graph, &result.components);
  result.dropped = full_graph.num_nodes - static_cast<std::int64_t>(result.nodes.size());
  const NeighborGraph graph = result.dropped > 0 ? full_graph.Induced(result.nodes) : full_graph;
  const std::int32_t n = graph.num_nodes;
  if (n <= options.dims + 1)
    throw InputError("isomap", "", "the largest component has only " + std::to_string(n) + " nodes");

  int landmarks = options.landmarks;
  if (landmarks < 0) landmarks = n <= options.full_isomap_max ? n : options.auto_landmarks;
  if (landmarks == 0 || landmarks > n) landmarks = n;
  std::vector<std::int32_t> sources(static_cast<std::size_t>(n));
  std::iota(sources.begin(), sources.end(), 0);
  if (landmarks < n) {
    Rng rng(options.seed);
    Shuffle(&rng, &sources);
    sources.resize(static_cast<std::size_t>(landmarks));
    std::sort(sources.begin(), sources.end());
  }
  result.landmarks_used = landmarks;
  const std::vector<float> rows = ShortestPathRows(graph, sources, options.threads, progress);
  const int d = options.dims;
  const std::size_t L = sources.size();

  // Squared geodesics among the landmarks (symmetrised against float round-off).
  Eigen::MatrixXf d2(L, L);
  for (std::size_t a = 0; a < L; ++a)
    for (std::size_t b = 0; b < L; ++b) {
      const float x = rows[a * n + sources[b]], y = rows[b * n + sources[a]];
      d2(a, b) = 0.25f * (x + y) * (x + y);
    }
  Eigen::VectorXd values;
  Eigen::MatrixXd vectors;
  TopEigen(d2, d, &values, &vectors);
  // All geodesics zero (every point the same): there is no shape to embed, only zeros.
  if (!(values(0) > 0))
    throw InputError("isomap", "", "all " + std::to_string(n) + " points coincide: nothing to embed");
  result.eigenvalues.assign(values.data(), values.data() + values.size());
  result.embedding.rows = n;
  result.embedding.cols = d;
  result.embedding.values.assign(static_cast<std::size_t>(n) * d, 0.0);
  if (landmarks == n) {
    for (std::int32_t i = 0; i < n; ++i)
      for (int c = 0; c < d; ++c)
        result.embedding.values[static_cast<std::size_t>(i) * d + c] =
            vectors(i, c) * std::sqrt(std::max(0.0, values(c)));
  } else {
    // Distance-based triangulation: y = -1/2 L# (δ - δ̄), L# rows v_c / sqrt(λ_c).
    Eigen::VectorXd mean_d2 = d2.cast<double>().colwise().mean().transpose();
    Eigen::MatrixXd pinv(d, L);
    for (int c = 0; c < d; ++c)
      pinv.row(c) = vectors.col(c).transpose() / std::sqrt(std::max(1e-12, values(c)));
    Eigen::VectorXd delta(L);
    for (std::int32_t i = 0; i < n; ++i) {
      for (std::size_t a = 0; a < L; ++a) {
        const double g = rows[a * n + i];
        delta(a) = g * g - mean_d2(a);
      }
      const Eigen::VectorXd y = -0.5 * pinv * delta;
      for (int c = 0; c < d; ++c) result.embedding.values[static_cast<std::size_t>(i) * d + c] = y(c);
    }
  }
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace o4a::analysis
