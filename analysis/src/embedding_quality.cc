#include "o4a/analysis/embedding_quality.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numeric>
#include <thread>

#include "o4a/core/errors.h"
#include "o4a/core/rng.h"
#include "o4a/core/shuffle.h"
#include "o4a/core/statistics.h"
#include "o4a/core/threads.h"

namespace o4a::analysis {
namespace {

double SquaredDistance(const PointTable& t, std::int64_t i, std::int64_t j) {
  double s = 0;
  for (int c = 0; c < t.cols; ++c) {
    const double d = t.at(i, c) - t.at(j, c);
    s += d * d;
  }
  return s;
}

void CheckRows(const PointTable& x, const PointTable& y) {
  if (x.rows != y.rows)
    throw InputError(
        "embedding quality", "rows",
        "the two point sets differ in length: " + std::to_string(x.rows) + " vs " + std::to_string(y.rows));
}

Eigen::MatrixXd Standardised(const PointTable& t) {
  Eigen::MatrixXd m =
      Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
          t.values.data(), t.rows, t.cols);
  m.rowwise() -= m.colwise().mean();
  const double norm = m.norm();
  if (norm <= 0) throw InputError("procrustes", "", "a point set has zero spread");
  return m / norm;
}

}  // namespace

PointTable SelectRows(const PointTable& table, const std::vector<std::int32_t>& rows) {
  PointTable out;
  out.rows = static_cast<std::int64_t>(rows.size());
  out.cols = table.cols;
  out.values.reserve(rows.size() * table.cols);
  for (auto r : rows) out.values.insert(out.values.end(), table.row(r), table.row(r) + table.cols);
  return out;
}

double Trustworthiness(const PointTable& x, const PointTable& y, int k, std::int64_t max_queries,
                       std::uint64_t seed) {
  CheckRows(x, y);
  const std::int64_t n = x.rows;
  if (k < 1 || 2 * n - 3 * k - 1 <= 0)
    throw InputError("trustworthiness", "k",
                     "k = " + std::to_string(k) + " is too large for " + std::to_string(n) + " points");
  std::vector<std::int64_t> queries(static_cast<std::size_t>(n));
  std::iota(queries.begin(), queries.end(), 0);
  if (n > max_queries) {
    Rng rng(seed);
    Shuffle(&rng, &queries);
    queries.resize(static_cast<std::size_t>(max_queries));
  }
  const int threads = ThreadsOrAllCores(0);
  std::vector<double> penalty(threads, 0.0);
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t)
    pool.emplace_back([&, t] {
      std::vector<std::int64_t> order(static_cast<std::size_t>(n));
      std::vector<std::int64_t> rank_in_x(static_cast<std::size_t>(n));
      std::vector<double> dx(static_cast<std::size_t>(n)), dy(static_cast<std::size_t>(n));
      for (std::size_t q = t; q < queries.size(); q += threads) {
        const std::int64_t i = queries[q];
        for (std::int64_t j = 0; j < n; ++j) {
          dx[j] = SquaredDistance(x, i, j);
          dy[j] = SquaredDistance(y, i, j);
        }
        dx[i] = dy[i] = -1.0;  // the point itself ranks 0
        std::iota(order.begin(), order.end(), 0);
        std::sort(order.begin(), order.end(),
                  [&](std::int64_t a, std::int64_t b) { return dx[a] != dx[b] ? dx[a] < dx[b] : a < b; });
        for (std::int64_t r = 0; r < n; ++r) rank_in_x[order[r]] = r;
        std::iota(order.begin(), order.end(), 0);
        std::partial_sort(
            order.begin(), order.begin() + k + 1, order.end(),
            [&](std::int64_t a, std::int64_t b) { return dy[a] != dy[b] ? dy[a] < dy[b] : a < b; });
        for (int r = 1; r <= k; ++r) penalty[t] += std::max<std::int64_t>(0, rank_in_x[order[r]] - k);
      }
    });
  for (auto& th : pool) th.join();
  const double total = std::accumulate(penalty.begin(), penalty.end(), 0.0) * static_cast<double>(n) /
                       static_cast<double>(queries.size());
  return 1.0 - total * 2.0 / (static_cast<double>(n) * k * (2.0 * n - 3.0 * k - 1.0));
}

double ProcrustesDisparity(const PointTable& x, const PointTable& y) {
  CheckRows(x, y);
  if (x.cols != y.cols)
    throw InputError(
        "procrustes", "cols",
        "the point sets differ in dimension: " + std::to_string(x.cols) + " vs " + std::to_string(y.cols));
  const Eigen::MatrixXd a = Standardised(x), b = Standardised(y);
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(b.transpose() * a);
  const double s = svd.singularValues().sum();
  return std::max(0.0, 1.0 - s * s);
}

double DistanceSpearman(const PointTable& x, const PointTable& y, std::int64_t pairs, std::uint64_t seed) {
  CheckRows(x, y);
  if (x.rows < 2) throw InputError("distance correlation", "", "needs at least 2 points");
  Rng rng(seed);
  const auto pick = [&] {
    return static_cast<std::int64_t>(rng.UniformInt(static_cast<std::uint64_t>(x.rows)));
  };
  std::vector<double> a, b;
  a.reserve(static_cast<std::size_t>(pairs));
  b.reserve(static_cast<std::size_t>(pairs));
  while (static_cast<std::int64_t>(a.size()) < pairs) {
    const std::int64_t i = pick(), j = pick();
    if (i == j) continue;
    a.push_back(std::sqrt(SquaredDistance(x, i, j)));
    b.push_back(std::sqrt(SquaredDistance(y, i, j)));
  }
  return SpearmanRho(a, b);
}

}  // namespace o4a::analysis
