#pragma once
// Ground-truth geodesic distances on the navigable space (the grid inflated by the
// agent radius): any-angle shortest paths by a lazy Theta*-style Dijkstra, exact for
// straight lines and accurate to a few centimetres around corners, unlike the 8%
// over-estimate of an 8-connected grid.
#include <cstdint>
#include <limits>
#include <list>
#include <memory>
#include <mutex>
#include <vector>

#include "o4a/core/pose.h"
#include "o4a/sim/occupancy_map.h"

namespace o4a::sim {

constexpr double kUnreachable = std::numeric_limits<double>::infinity();

// Geodesic distance from every navigable cell to one source point.
class DistanceField {
 public:
  const Point2& source() const { return source_; }
  // Distance from p to the source; kUnreachable when p is not navigable (after snapping
  // by up to `snap_m` to the nearest navigable cell) or beyond the field's bound.
  double At(const Point2& p) const;
  // Value at a cell centre (kUnreachable when not reached).
  double AtCell(int cx, int cy) const;
  // The next corner of the shortest path from p to the source (or the source itself).
  Point2 NextWaypoint(const Point2& p) const;
  // The whole polyline from p to the source (empty when unreachable).
  std::vector<Point2> PathFrom(const Point2& p) const;
  double max_reached() const { return max_reached_; }

 private:
  friend class GeodesicOracle;
  const NavigableSpace* space_ = nullptr;
  Point2 source_;
  std::vector<float> dist_;           // per cell
  std::vector<std::int32_t> parent_;  // parent cell, or kSourceParent
  double max_reached_ = 0.0;
  double snap_m_ = 0.3;
  // The cell within snapping distance whose path gives p its value (-1 when none).
  int BestCell(const Point2& p, double* value, Point2* via) const;
};

class GeodesicOracle {
 public:
  struct Options {
    double snap_m = 0.3;   // queries off the navigable space snap this far
    int cache_fields = 8;  // Distance() keeps this many fields (by target cell)
    bool IsValid(std::string* why) const;
  };

  explicit GeodesicOracle(const NavigableSpace& space) : GeodesicOracle(space, Options{}) {}
  GeodesicOracle(const NavigableSpace& space, Options options);

  // The field from `source`, optionally stopping at `max_distance` metres.
  DistanceField FieldFrom(const Point2& source, double max_distance = kUnreachable) const;
  // Geodesic distance between two points (the field of `to` is cached; thread-safe).
  double Distance(const Point2& from, const Point2& to) const;
  // The next corner of the shortest path from `from` to `to` (same cache).
  Point2 NextWaypoint(const Point2& from, const Point2& to) const;
  bool LineOfSight(const Point2& a, const Point2& b) const;
  const NavigableSpace& space() const { return space_; }

 private:
  std::shared_ptr<const DistanceField> CachedField(const Point2& to) const;
  const NavigableSpace& space_;
  Options options_;
  mutable std::mutex cache_mutex_;
  mutable std::list<std::pair<int, std::shared_ptr<const DistanceField>>> cache_;
};

}  // namespace o4a::sim
