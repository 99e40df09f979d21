#include "o4a/sim/geodesic.h"

#include <cmath>
#include <queue>

#include "o4a/core/errors.h"

namespace o4a::sim {

namespace {

constexpr std::int32_t kSourceParent = -2;
constexpr std::int32_t kNoParent = -1;

// Cells crossed by the segment a→b (Amanatides–Woo), all navigable?
bool SegmentClear(const NavigableSpace& space, const Point2& a, const Point2& b) {
  const GridGeometry& g = space.geometry;
  const double ax = (a.x - g.origin.x) / g.resolution, ay = (a.y - g.origin.y) / g.resolution;
  const double bx = (b.x - g.origin.x) / g.resolution, by = (b.y - g.origin.y) / g.resolution;
  int cx = static_cast<int>(std::floor(ax)), cy = static_cast<int>(std::floor(ay));
  const int ex = static_cast<int>(std::floor(bx)), ey = static_cast<int>(std::floor(by));
  const double dx = bx - ax, dy = by - ay;
  const int sx = dx > 0 ? 1 : -1, sy = dy > 0 ? 1 : -1;
  const double inv_dx = dx != 0 ? std::abs(1.0 / dx) : kUnreachable;
  const double inv_dy = dy != 0 ? std::abs(1.0 / dy) : kUnreachable;
  double t_max_x = dx != 0 ? ((sx > 0 ? (cx + 1 - ax) : (ax - cx)) * inv_dx) : kUnreachable;
  double t_max_y = dy != 0 ? ((sy > 0 ? (cy + 1 - ay) : (ay - cy)) * inv_dy) : kUnreachable;
  int steps = std::abs(ex - cx) + std::abs(ey - cy);
  if (!space.IsNavigable(cx, cy)) return false;
  while (steps-- > 0) {
    if (t_max_x < t_max_y) {
      cx += sx;
      t_max_x += inv_dx;
    } else {
      cy += sy;
      t_max_y += inv_dy;
    }
    if (!space.IsNavigable(cx, cy)) return false;
  }
  return true;
}

}  // namespace

bool GeodesicOracle::Options::IsValid(std::string* why) const {
  if (!(snap_m >= 0.0) || cache_fields < 1) {
    if (why) *why = "snap_m must be >= 0 and cache_fields >= 1";
    return false;
  }
  return true;
}

GeodesicOracle::GeodesicOracle(const NavigableSpace& space, Options options)
    : space_(space), options_(options) {
  std::string why;
  O4A_CHECK(options_.IsValid(&why), why);
}

bool GeodesicOracle::LineOfSight(const Point2& a, const Point2& b) const {
  return SegmentClear(space_, a, b);
}

DistanceField GeodesicOracle::FieldFrom(const Point2& source, double max_distance) const {
  const GridGeometry& g = space_.geometry;
  DistanceField field;
  field.space_ = &space_;
  field.snap_m_ = options_.snap_m;
  field.source_ = source;
  const size_t n = static_cast<size_t>(g.width) * g.height;
  field.dist_.assign(n, std::numeric_limits<float>::infinity());
  field.parent_.assign(n, kNoParent);

  // Seed: the cells around the source that see it directly.
  int sx, sy;
  g.ToCell(source, &sx, &sy);
  using Entry = std::pair<double, std::int32_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
  std::vector<double> g_cost(n, kUnreachable);
  std::vector<std::uint8_t> seed(n, 0);
  const int snap_cells = static_cast<int>(std::ceil(options_.snap_m / g.resolution)) + 1;
  for (int r = 0; r <= snap_cells && queue.empty(); ++r) {
    for (int y = sy - r; y <= sy + r; ++y)
      for (int x = sx - r; x <= sx + r; ++x) {
        if (std::max(std::abs(x - sx), std::abs(y - sy)) != r || !space_.IsNavigable(x, y)) continue;
        const Point2 c = g.CellCenter(x, y);
        const double d = o4a::Distance(c, source);
        if (d > options_.snap_m + g.resolution) continue;
        const std::int32_t id = g.Index(x, y);
        g_cost[id] = d;
        field.parent_[id] = kSourceParent;
        seed[id] = 1;
        queue.push({d, id});
      }
  }

  std::vector<std::uint8_t> closed(n, 0);
  auto point_of = [&](std::int32_t parent) {
    return parent == kSourceParent ? source : g.CellCenter(parent % g.width, parent / g.width);
  };
  auto cost_of = [&](std::int32_t parent) { return parent == kSourceParent ? 0.0 : g_cost[parent]; };
  static const int kDx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
  static const int kDy[8] = {0, 0, 1, -1, 1, -1, 1, -1};

  while (!queue.empty()) {
    const auto [d, id] = queue.top();
    queue.pop();
    if (closed[id] || d > g_cost[id]) continue;
    const int cx = id % g.width, cy = id / g.width;
    const Point2 here = g.CellCenter(cx, cy);
    // Lazy Theta*: the parent was assumed visible when this cell was queued; check now,
    // and fall back to the best finished neighbour if it is not.
    if (!seed[id] && !SegmentClear(space_, point_of(field.parent_[id]), here)) {
      double best = kUnreachable;
      std::int32_t best_parent = kNoParent;
      for (int k = 0; k < 8; ++k) {
        const int nx = cx + kDx[k], ny = cy + kDy[k];
        if (!space_.IsNavigable(nx, ny)) continue;
        const std::int32_t nid = g.Index(nx, ny);
        if (!closed[nid]) continue;
        const double c = g_cost[nid] + g.resolution * std::hypot(kDx[k], kDy[k]);
        if (c < best) {
          best = c;
          best_parent = nid;
        }
      }
      if (best_parent == kNoParent) continue;
      g_cost[id] = best;
      field.parent_[id] = best_parent;
    }
    closed[id] = 1;
    field.dist_[id] = static_cast<float>(g_cost[id]);
    field.max_reached_ = std::max(field.max_reached_, g_cost[id]);
    if (g_cost[id] > max_distance) continue;
    const std::int32_t parent = field.parent_[id];
    const Point2 parent_point = point_of(parent);
    const double parent_cost = cost_of(parent);
    for (int k = 0; k < 8; ++k) {
      const int nx = cx + kDx[k], ny = cy + kDy[k];
      if (!space_.IsNavigable(nx, ny)) continue;
      // No cutting corners between two blocked cells.
      if (kDx[k] != 0 && kDy[k] != 0 &&
          (!space_.IsNavigable(cx + kDx[k], cy) || !space_.IsNavigable(cx, cy + kDy[k])))
        continue;
      const std::int32_t nid = g.Index(nx, ny);
      if (closed[nid]) continue;
      const double c = parent_cost + o4a::Distance(parent_point, g.CellCenter(nx, ny));
      if (c < g_cost[nid]) {
        g_cost[nid] = c;
        field.parent_[nid] = parent;
        queue.push({c, nid});
      }
    }
  }
  return field;
}

double GeodesicOracle::Distance(const Point2& from, const Point2& to) const {
  return CachedField(to)->At(from);
}

Point2 GeodesicOracle::NextWaypoint(const Point2& from, const Point2& to) const {
  return CachedField(to)->NextWaypoint(from);
}

std::shared_ptr<const DistanceField> GeodesicOracle::CachedField(const Point2& to) const {
  const GridGeometry& g = space_.geometry;
  int tx, ty;
  g.ToCell(to, &tx, &ty);
  // Fields are cached by the target's cell; the exact target point matters below a
  // cell, so the key includes a sub-cell quantisation.
  const int sub_x = static_cast<int>(std::floor(((to.x - g.origin.x) / g.resolution - tx) * 4));
  const int sub_y = static_cast<int>(std::floor(((to.y - g.origin.y) / g.resolution - ty) * 4));
  const int key = (g.Contains(tx, ty) ? g.Index(tx, ty) : -1) * 16 + sub_y * 4 + sub_x;
  std::shared_ptr<const DistanceField> field;
  {
    std::lock_guard<std::mutex> lock(cache_mutex_);
    for (auto it = cache_.begin(); it != cache_.end(); ++it) {
      if (it->first == key) {
        field = it->second;
        cache_.splice(cache_.begin(), cache_, it);
        break;
      }
    }
  }
  if (!field) {
    field = std::make_shared<const DistanceField>(FieldFrom(to));
    std::lock_guard<std::mutex> lock(cache_mutex_);
    cache_.emplace_front(key, field);
    while (static_cast<int>(cache_.size()) > options_.cache_fields) cache_.pop_back();
  }
  return field;
}

double DistanceField::AtCell(int cx, int cy) const {
  if (!space_->geometry.Contains(cx, cy)) return kUnreachable;
  const float d = dist_[space_->geometry.Index(cx, cy)];
  return std::isfinite(d) ? d : kUnreachable;
}

int DistanceField::BestCell(const Point2& p, double* value, Point2* via) const {
  const GridGeometry& g = space_->geometry;
  int px, py;
  g.ToCell(p, &px, &py);
  const int reach = std::max(1, static_cast<int>(std::ceil(snap_m_ / g.resolution)));
  double best = kUnreachable;
  int best_cell = -1;
  Point2 best_via = source_;
  // Nearest rings first: a point on the navigable space uses its own neighbourhood.
  for (int r = 1; r <= reach && best_cell < 0; ++r) {
    for (int y = py - r; y <= py + r; ++y)
      for (int x = px - r; x <= px + r; ++x) {
        if (!g.Contains(x, y)) continue;
        const int id = g.Index(x, y);
        if (!std::isfinite(dist_[id])) continue;
        const Point2 c = g.CellCenter(x, y);
        if (o4a::Distance(c, p) > snap_m_ + g.resolution) continue;
        // Go straight to the cell's parent when p sees it (exact any-angle value).
        const std::int32_t parent = parent_[id];
        const Point2 q = parent == kSourceParent ? source_ : g.CellCenter(parent % g.width, parent / g.width);
        const double gq = parent == kSourceParent ? 0.0 : dist_[parent];
        double v;
        Point2 through;
        if (parent >= 0 || parent == kSourceParent) {
          if (SegmentClear(*space_, p, q)) {
            v = o4a::Distance(p, q) + gq;
            through = q;
          } else {
            v = o4a::Distance(p, c) + dist_[id];
            through = c;
          }
        } else {
          v = o4a::Distance(p, c) + dist_[id];
          through = c;
        }
        if (v < best) {
          best = v;
          best_cell = id;
          best_via = through;
        }
      }
  }
  if (value) *value = best;
  if (via) *via = best_via;
  return best_cell;
}

double DistanceField::At(const Point2& p) const {
  double v;
  BestCell(p, &v, nullptr);
  return v;
}

Point2 DistanceField::NextWaypoint(const Point2& p) const {
  Point2 via;
  double v;
  if (BestCell(p, &v, &via) < 0) return p;
  return via;
}

std::vector<Point2> DistanceField::PathFrom(const Point2& p) const {
  std::vector<Point2> path;
  double v;
  Point2 via;
  int cell = BestCell(p, &v, &via);
  if (cell < 0) return path;
  path.push_back(p);
  const GridGeometry& g = space_->geometry;
  // Follow parents from the cell we went through.
  std::int32_t id = cell;
  if (o4a::Distance(via, g.CellCenter(cell % g.width, cell / g.width)) > 1e-9) id = parent_[cell];
  for (int guard = 0; id >= 0 && guard < static_cast<int>(parent_.size()); ++guard) {
    path.push_back(g.CellCenter(id % g.width, id / g.width));
    id = parent_[id];
  }
  path.push_back(source_);
  return path;
}

}  // namespace o4a::sim
