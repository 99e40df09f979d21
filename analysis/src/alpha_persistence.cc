#include "o4a/analysis/alpha_persistence.h"

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>
#include <CGAL/exceptions.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>
#include <sstream>

#include "o4a/core/errors.h"

namespace o4a::analysis {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using VertexBase = CGAL::Triangulation_vertex_base_with_info_2<std::int32_t, Kernel>;
using FaceBase = CGAL::Triangulation_face_base_with_info_2<std::int32_t, Kernel>;
using Tds = CGAL::Triangulation_data_structure_2<VertexBase, FaceBase>;
using Delaunay = CGAL::Delaunay_triangulation_2<Kernel, Tds>;
using Point = Kernel::Point_2;

struct UnionFind {
  std::vector<std::int32_t> parent;
  explicit UnionFind(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  std::int32_t Find(std::int32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }
};

struct Edge {
  double value;         // squared alpha
  std::int32_t u, v;    // vertex ids
  std::int32_t f1, f2;  // incident faces (dual vertices); the outside is num_faces
};

}  // namespace

bool PersistenceOptions::IsValid(std::string* why) const {
  if (!(min_persistence >= 0)) {
    if (why) *why = "min_persistence must be ≥ 0";
    return false;
  }
  return true;
}

int PersistenceDiagram::BettiAt(int dim, double alpha) const {
  int count = 0;
  for (const auto& b : bars)
    if (b.dim == dim && b.birth <= alpha && alpha < b.death) ++count;
  return count;
}

std::vector<PersistenceBar> PersistenceDiagram::Holes() const {
  std::vector<PersistenceBar> out;
  for (const auto& b : bars)
    if (b.dim == 1) out.push_back(b);
  return out;
}

std::string PersistenceDiagram::BriefReport() const {
  std::ostringstream s;
  s.precision(4);
  int h0 = 0, h1 = 0;
  for (const auto& b : bars) (b.dim == 0 ? h0 : h1)++;
  s << "alpha persistence: " << num_points << " points, " << num_triangles << " triangles, " << h0
    << " H0 and " << h1 << " H1 bars";
  const auto holes = Holes();
  for (std::size_t i = 0; i < std::min<std::size_t>(3, holes.size()); ++i)
    s << (i ? ", " : "; longest holes ") << "[" << holes[i].birth << ", " << holes[i].death << ")";
  s << ", " << seconds << " s";
  return s.str();
}

namespace {
PersistenceDiagram AlphaPersistence2DUnguarded(const PointTable& points, const PersistenceOptions& options);
}  // namespace

// CGAL reports a failed precondition as an exception of its own; the CLI knows only o4a's.
PersistenceDiagram AlphaPersistence2D(const PointTable& points, const PersistenceOptions& options) {
  try {
    return AlphaPersistence2DUnguarded(points, options);
  } catch (const CGAL::Failure_exception& e) {
    throw NumericalError(std::string("persistence: CGAL failed: ") + e.what());
  }
}

namespace {
PersistenceDiagram AlphaPersistence2DUnguarded(const PointTable& points, const PersistenceOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) throw InputError("persistence options", "", why);
  if (points.cols != 2)
    throw InputError("persistence", "cols",
                     "alpha persistence needs 2-D points, got " + std::to_string(points.cols) + " columns");
  if (points.rows < 3) throw InputError("persistence", "rows", "needs at least 3 points");
  for (std::int64_t i = 0; i < points.rows; ++i)
    if (!std::isfinite(points.at(i, 0)) || !std::isfinite(points.at(i, 1)))
      throw InputError("persistence", "row " + std::to_string(i), "a coordinate is NaN or infinite");
  const auto start = std::chrono::steady_clock::now();
  std::vector<std::pair<Point, std::int32_t>> input;
  input.reserve(static_cast<std::size_t>(points.rows));
  for (std::int64_t i = 0; i < points.rows; ++i)
    input.push_back({Point(points.at(i, 0), points.at(i, 1)), static_cast<std::int32_t>(i)});
  Delaunay dt;
  dt.insert(input.begin(), input.end());  // spatially sorted insertion; duplicates merged
  if (dt.dimension() < 2)
    throw InputError("persistence", "", "the points are collinear: no 2-D alpha complex");

  // Renumber the vertices that survived duplicate merging, and the finite faces.
  std::int32_t nv = 0;
  for (auto v = dt.finite_vertices_begin(); v != dt.finite_vertices_end(); ++v) v->info() = nv++;
  std::vector<double> face_value;
  std::vector<Point> face_centre;
  for (auto f = dt.finite_faces_begin(); f != dt.finite_faces_end(); ++f) {
    f->info() = static_cast<std::int32_t>(face_value.size());
    const Point c = CGAL::circumcenter(f->vertex(0)->point(), f->vertex(1)->point(), f->vertex(2)->point());
    face_value.push_back(CGAL::squared_distance(c, f->vertex(0)->point()));
    face_centre.push_back(c);
  }
  const std::int32_t outside = static_cast<std::int32_t>(face_value.size());
  for (auto f = dt.all_faces_begin(); f != dt.all_faces_end(); ++f)
    if (dt.is_infinite(f)) f->info() = outside;

  std::vector<Edge> edges;
  edges.reserve(face_value.size() * 3 / 2 + 8);
  for (auto e = dt.finite_edges_begin(); e != dt.finite_edges_end(); ++e) {
    const auto f = e->first;
    const int i = e->second;
    const auto g = f->neighbor(i);
    const Point& p = f->vertex(Delaunay::cw(i))->point();
    const Point& q = f->vertex(Delaunay::ccw(i))->point();
    double value = 0.25 * CGAL::squared_distance(p, q);
    bool gabriel = true;
    double coface_min = std::numeric_limits<double>::infinity();
    for (const auto& [face, opposite] :
         {std::make_pair(f, f->vertex(i)), std::make_pair(g, g->vertex(g->index(f)))}) {
      if (dt.is_infinite(face)) continue;
      coface_min = std::min(coface_min, face_value[face->info()]);
      const Point& o = opposite->point();
      if ((p.x() - o.x()) * (q.x() - o.x()) + (p.y() - o.y()) * (q.y() - o.y()) < 0) gabriel = false;
    }
    if (!gabriel) value = coface_min;  // attached: enters with its first triangle
    edges.push_back({value, f->vertex(Delaunay::cw(i))->info(), f->vertex(Delaunay::ccw(i))->info(),
                     f->info(), g->info()});
  }
  std::sort(edges.begin(), edges.end(), [](const Edge& a, const Edge& b) { return a.value < b.value; });

  PersistenceDiagram out;
  out.num_points = nv;
  out.num_triangles = outside;
  // H0: every vertex is born at 0; an edge joining two components kills one.
  UnionFind primal(static_cast<std::size_t>(nv));
  std::vector<std::int32_t> size(static_cast<std::size_t>(nv), 1);  // distinct points per root
  std::int32_t largest = 1;
  out.alpha_connected_95 = nv == 1 ? 0.0 : std::numeric_limits<double>::infinity();
  std::vector<char> positive(edges.size(), 0);
  for (std::size_t k = 0; k < edges.size(); ++k) {
    const std::int32_t a = primal.Find(edges[k].u), b = primal.Find(edges[k].v);
    if (a == b) {
      positive[k] = 1;
      continue;
    }
    primal.parent[a] = b;
    size[b] += size[a];
    const double death = std::sqrt(edges[k].value);
    if (largest < 0.95 * nv && size[b] >= 0.95 * nv) out.alpha_connected_95 = death;
    largest = std::max(largest, size[b]);
    if (death > options.min_persistence) out.bars.push_back({0, 0.0, death});
  }
  out.bars.push_back({0, 0.0, std::numeric_limits<double>::infinity()});
  // H1: in decreasing order, each positive edge merges two dual components; the one whose
  // largest triangle is smaller (born later in reverse) dies: its hole lived [edge, triangle).
  UnionFind dual(static_cast<std::size_t>(outside) + 1);
  std::vector<double> rep_value(face_value);
  rep_value.push_back(std::numeric_limits<double>::infinity());
  std::vector<std::int32_t> rep_face(static_cast<std::size_t>(outside) + 1);
  std::iota(rep_face.begin(), rep_face.end(), 0);
  for (std::size_t k = edges.size(); k-- > 0;) {
    if (!positive[k]) continue;
    std::int32_t a = dual.Find(edges[k].f1), b = dual.Find(edges[k].f2);
    if (a == b) continue;
    if (rep_value[a] < rep_value[b]) std::swap(a, b);  // a survives
    const double birth = std::sqrt(edges[k].value), death = std::sqrt(rep_value[b]);
    if (death - birth > options.min_persistence) {
      const Point& c = face_centre[rep_face[b]];
      out.bars.push_back({1, birth, death, c.x(), c.y()});
    }
    dual.parent[b] = a;
  }
  std::stable_sort(out.bars.begin(), out.bars.end(), [](const PersistenceBar& p, const PersistenceBar& q) {
    if (p.dim != q.dim) return p.dim < q.dim;
    return p.Persistence() > q.Persistence();
  });
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}
}  // namespace

}  // namespace o4a::analysis
