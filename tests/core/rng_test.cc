#include "o4a/core/rng.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "o4a/core/shuffle.h"

namespace o4a {
namespace {

TEST(Rng, SameSeedSameSequence) {
  Rng a(42), b(42), c(43);
  bool differs = false;
  for (int i = 0; i < 100; ++i) {
    const auto x = a.NextU64();
    EXPECT_EQ(x, b.NextU64());
    differs |= x != c.NextU64();
  }
  EXPECT_TRUE(differs);
}

TEST(Rng, ShuffleIsASeededPermutation) {
  std::vector<int> a(50), b;
  for (int i = 0; i < 50; ++i) a[i] = i;
  b = a;
  Rng ra(7), rb(7);
  Shuffle(&ra, &a);
  Shuffle(&rb, &b);
  EXPECT_EQ(a, b);  // the same seed, the same order
  std::vector<int> sorted = a;
  std::sort(sorted.begin(), sorted.end());
  for (int i = 0; i < 50; ++i) EXPECT_EQ(sorted[i], i);
  int moved = 0;
  for (int i = 0; i < 50; ++i) moved += a[i] != i;
  EXPECT_GT(moved, 40);
  std::vector<int> empty;
  Shuffle(&ra, &empty);
  EXPECT_TRUE(empty.empty());
}

TEST(Rng, DerivedStreamsAreIndependentAndStable) {
  const Rng base(7);
  Rng s1 = base.Derive(streams::kCollection), s2 = base.Derive(streams::kEpisodes);
  Rng s1_again = base.Derive(streams::kCollection);
  EXPECT_NE(s1.NextU64(), s2.NextU64());
  s1 = base.Derive(streams::kCollection);
  EXPECT_EQ(s1.NextU64(), s1_again.NextU64());
}

TEST(Rng, UniformMomentsAndBounds) {
  Rng r(1);
  double sum = 0, sum2 = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double u = r.Uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
    sum2 += u * u;
  }
  EXPECT_NEAR(sum / n, 0.5, 0.005);
  EXPECT_NEAR(sum2 / n - (sum / n) * (sum / n), 1.0 / 12, 0.002);
  int counts[5] = {0};
  for (int i = 0; i < 50000; ++i) ++counts[r.UniformInt(5)];
  for (int c : counts) EXPECT_NEAR(c, 10000, 400);
  double ns = 0, ns2 = 0;
  for (int i = 0; i < n; ++i) {
    const double z = r.Normal();
    ns += z;
    ns2 += z * z;
  }
  EXPECT_NEAR(ns / n, 0.0, 0.01);
  EXPECT_NEAR(ns2 / n, 1.0, 0.02);
}

}  // namespace
}  // namespace o4a
