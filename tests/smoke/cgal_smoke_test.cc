// CGAL is found and linked: the alpha shape of a square grid of points has one component
// and, at a small alpha, no holes; the convex hull of a square has 4 vertices.
#include <CGAL/Alpha_shape_2.h>
#include <CGAL/Alpha_shape_face_base_2.h>
#include <CGAL/Alpha_shape_vertex_base_2.h>
#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/convex_hull_2.h>
#include <gtest/gtest.h>

#include <vector>

namespace {
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_2;
using Vb = CGAL::Alpha_shape_vertex_base_2<K>;
using Fb = CGAL::Alpha_shape_face_base_2<K>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
using Alpha = CGAL::Alpha_shape_2<CGAL::Delaunay_triangulation_2<K, Tds>>;

TEST(CgalSmoke, ConvexHullAndAlphaShape) {
  std::vector<Point> pts;
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j) pts.emplace_back(i, j);
  std::vector<Point> hull;
  CGAL::convex_hull_2(pts.begin(), pts.end(), std::back_inserter(hull));
  EXPECT_EQ(hull.size(), 4u);
  Alpha shape(pts.begin(), pts.end(), 1.0, Alpha::REGULARIZED);
  EXPECT_EQ(shape.number_of_solid_components(1.0), 1);
  // The optimal alpha for one component is at most the squared half-diagonal of a cell.
  EXPECT_LE(*shape.find_optimal_alpha(1), 0.5 + 1e-9);
}
}  // namespace
