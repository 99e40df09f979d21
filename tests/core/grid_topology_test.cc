#include "o4a/core/grid_topology.h"

#include <gtest/gtest.h>

namespace o4a {
namespace {

std::vector<std::uint8_t> Box(int w, int h) {
  std::vector<std::uint8_t> m(static_cast<size_t>(w) * h, 0);
  for (int y = 1; y < h - 1; ++y)
    for (int x = 1; x < w - 1; ++x) m[y * w + x] = 1;
  return m;
}

void Block(std::vector<std::uint8_t>* m, int w, int x0, int y0, int x1, int y1) {
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) (*m)[y * w + x] = 0;
}

TEST(GridTopology, EmptyRoomHasNoHoles) {
  const auto m = Box(40, 30);
  const auto t = ComputeGridTopology(m, 40, 30, 4);
  EXPECT_EQ(t.b0, 1);
  EXPECT_EQ(t.b1, 0);
}

TEST(GridTopology, KRectangularObstaclesGiveKHoles) {
  for (int k = 1; k <= 4; ++k) {
    auto m = Box(80, 30);
    for (int i = 0; i < k; ++i) Block(&m, 80, 5 + 18 * i, 10, 12 + 18 * i, 20);
    const auto t = ComputeGridTopology(m, 80, 30, 4);
    EXPECT_EQ(t.b1, k);
    EXPECT_EQ(t.b0, 1);
  }
}

TEST(GridTopology, SpeckleBelowMinimumIsCountedApart) {
  auto m = Box(40, 30);
  Block(&m, 40, 10, 10, 11, 11);  // one cell
  Block(&m, 40, 20, 10, 26, 16);  // 36 cells
  const auto t = ComputeGridTopology(m, 40, 30, 4);
  EXPECT_EQ(t.b1, 1);
  EXPECT_EQ(t.small_holes, 1);
  ASSERT_EQ(t.hole_cells.size(), 1u);
  EXPECT_EQ(t.hole_cells[0], 36);
}

TEST(GridTopology, WallSplitsIntoTwoComponents) {
  auto m = Box(40, 30);
  Block(&m, 40, 20, 0, 21, 30);
  EXPECT_EQ(ComputeGridTopology(m, 40, 30, 4).b0, 2);
  const auto labels = LabelComponents(m, 40, 30, 8);
  EXPECT_EQ(labels.sizes.size(), 2u);
  EXPECT_EQ(labels.label[0], -1);
}

}  // namespace
}  // namespace o4a
