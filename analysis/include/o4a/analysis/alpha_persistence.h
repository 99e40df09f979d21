#pragma once
// Persistent homology of the 2-D alpha filtration of a point set: components (H0) and holes
// (H1). The Delaunay triangulation and its alpha values come from CGAL (a simplex enters at
// its smallest empty circumcircle, Edelsbrunner's alpha complex); the pairing is our own
// union-find: H0 on the edges in increasing order, H1 on the dual graph (triangles + the
// outside) in decreasing order, by Alexander duality. O(M log M) for M simplices.
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "o4a/core/point_table.h"

namespace o4a::analysis {

struct PersistenceBar {
  int dim = 0;         // 0 component, 1 hole
  double birth = 0.0;  // alpha radius (the units of the points, not squared)
  double death = std::numeric_limits<double>::infinity();
  // For holes: the centre of the last triangle to fill it (a point inside the hole).
  double x = 0.0, y = 0.0;
  double Persistence() const { return death - birth; }
};

struct PersistenceOptions {
  double min_persistence = 0.0;  // bars shorter than this (alpha radius) are dropped
  bool IsValid(std::string* why) const;
};

struct PersistenceDiagram {
  std::vector<PersistenceBar> bars;  // H0 then H1, each by decreasing persistence
  std::int64_t num_points = 0;
  std::int64_t num_triangles = 0;
  // The smallest alpha radius at which one component holds ≥ 95 % of the distinct points: the
  // scale where the sampling has closed up.
  double alpha_connected_95 = 0.0;
  double seconds = 0.0;
  // Betti numbers of the alpha complex at radius `alpha` (bars alive there).
  int BettiAt(int dim, double alpha) const;
  std::vector<PersistenceBar> Holes() const;  // the H1 bars, longest first
  std::string BriefReport() const;
};

// Needs ≥ 3 points with 2 columns, not all collinear. Duplicates are merged.
PersistenceDiagram AlphaPersistence2D(const PointTable& points, const PersistenceOptions& options = {});

}  // namespace o4a::analysis
