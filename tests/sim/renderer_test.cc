#include "o4a/sim/renderer.h"

#include <gtest/gtest.h>

#include <cmath>

#include "o4a/sim/map_loader.h"
#include "sim/sim_test_util.h"

namespace o4a::sim {
namespace {

double MeanAbsDiff(const Image& a, const Image& b) {
  double s = 0;
  for (size_t i = 0; i < a.rgb.size(); ++i) s += std::abs(int(a.rgb[i]) - int(b.rgb[i]));
  return s / a.rgb.size();
}

TEST(Renderer, DefaultOptionsAreValid) {
  std::string why;
  EXPECT_TRUE(Renderer::Options{}.IsValid(&why)) << why;
}

TEST(Renderer, WallAheadSpansTheRowsPerspectiveGives) {
  auto map = std::make_shared<const OccupancyMap>(test::Room(10.0, 20.0));
  Renderer::Options o;
  o.width = 64;
  o.height = 64;
  const Renderer r(map, o);
  const double f = 32.0 / std::tan(DegToRad(45.0));
  for (double d : {1.0, 2.0, 4.0, 8.0}) {
    const Pose2 pose{10.0 - d, 10.0, 0.0};
    const auto span = r.WallSpan(pose, 32);
    EXPECT_NEAR(span.depth_m, d, 0.03) << d;
    EXPECT_NEAR(span.top, 32.0 - f * 1.5 / d, 0.05 * f / d) << d;
    EXPECT_NEAR(span.bottom, 32.0 + f * 1.0 / d, 0.05 * f / d) << d;
    // Off-centre columns see the same plane at the same depth (no fish-eye).
    EXPECT_NEAR(r.WallSpan(pose, 5).depth_m, d, 0.05) << d;
  }
  // Farther walls cover fewer rows.
  EXPECT_GT(r.WallSpan({6.0, 10.0, 0.0}, 32).bottom, r.WallSpan({2.0, 10.0, 0.0}, 32).bottom);
}

TEST(Renderer, RowsOutsideTheSpanAreFloorAndCeiling) {
  auto map = std::make_shared<const OccupancyMap>(test::Room(10.0, 4.0));
  const Renderer r(map, Renderer::Options{});
  const Pose2 pose{6.0, 2.0, 0.0};
  const Image img = r.Render(pose);
  const auto span = r.WallSpan(pose, 32);
  const int first_floor = static_cast<int>(std::ceil(span.bottom - 0.5));
  // The pixel just below the wall differs from the wall just above it.
  const auto* wall = img.pixel(32, first_floor - 2);
  const auto* floor = img.pixel(32, first_floor + 1);
  EXPECT_GT(std::abs(wall[0] - floor[0]) + std::abs(wall[1] - floor[1]) + std::abs(wall[2] - floor[2]), 15);
}

TEST(Renderer, DeterministicAndBackCameraIsTurnedAround) {
  auto map = std::make_shared<const OccupancyMap>(
      LoadMapServerYaml(std::string(O4A_SOURCE_DIR) + "/maps/apartment.yaml"));
  const Renderer r(map, Renderer::Options{});
  const Pose2 p{2.0, 7.0, 0.3};
  EXPECT_EQ(r.Render(p).rgb, r.Render(p).rgb);
  EXPECT_GT(MeanAbsDiff(r.Render(p), r.Render({p.x, p.y, p.theta + kPi})), 5.0);
}

TEST(Renderer, RoomsAreFoundAndViewsOfOneRoomLookAlike) {
  auto map = std::make_shared<const OccupancyMap>(
      LoadMapServerYaml(std::string(O4A_SOURCE_DIR) + "/maps/apartment.yaml"));
  const Renderer r(map, Renderer::Options{});
  EXPECT_GE(r.num_rooms(), 3);
  // Two nearby poses in the living room vs. the same heading in the bedroom.
  const Image living_a = r.Render({1.5, 7.5, -0.5});
  const Image living_b = r.Render({1.75, 7.5, -0.5});
  const Image bedroom = r.Render({8.0, 7.5, -0.5});
  EXPECT_LT(MeanAbsDiff(living_a, living_b), MeanAbsDiff(living_a, bedroom));
  // Not trivially unique either: a small step changes the view.
  EXPECT_GT(MeanAbsDiff(living_a, living_b), 0.5);
}

}  // namespace
}  // namespace o4a::sim
