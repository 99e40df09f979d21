#include "o4a/sim/episode_sampler.h"

#include <gtest/gtest.h>

#include "o4a/sim/map_loader.h"
#include "sim/sim_test_util.h"

namespace o4a::sim {
namespace {

TEST(EpisodeSampler, DefaultOptionsAreValidAndBinsAreThePapers) {
  std::string why;
  EXPECT_TRUE(EpisodeSamplerOptions{}.IsValid(&why)) << why;
  const auto bins = PaperBins();
  ASSERT_EQ(bins.size(), 4u);
  EXPECT_EQ(bins[0].name, "easy");
  EXPECT_DOUBLE_EQ(bins[0].min_m, 1.5);
  EXPECT_DOUBLE_EQ(bins[2].max_m, 10.0);
  EXPECT_TRUE(std::isinf(bins[3].max_m));
}

TEST(EpisodeSampler, EveryEpisodeFallsInItsBinAndIsReproducible) {
  SimulatorOptions so;
  so.camera.width = so.camera.height = 16;
  const World world(LoadMapServerYaml(std::string(O4A_SOURCE_DIR) + "/maps/office_loop.yaml"), so,
                    "office_loop");
  EpisodeSamplerOptions o;
  o.episodes_per_bin = 12;
  const EpisodeSet a = SampleEpisodes(world, o, 5), b = SampleEpisodes(world, o, 5),
                   c = SampleEpisodes(world, o, 6);
  ASSERT_EQ(a.per_bin, (std::vector<int>{12, 12, 12, 12}));
  for (const auto& e : a.episodes) {
    const auto& bin = a.bins[e.bin];
    EXPECT_GE(e.geodesic_m, bin.min_m - 0.05);
    EXPECT_LT(e.geodesic_m, bin.max_m + 0.05);
    EXPECT_NEAR(world.oracle().Distance(e.start.position(), e.goal.position()), e.geodesic_m, 0.1);
    EXPECT_TRUE(world.space().IsNavigable(e.start.position()));
    EXPECT_TRUE(world.space().IsNavigable(e.goal.position()));
  }
  for (size_t i = 0; i < a.episodes.size(); ++i) {
    EXPECT_EQ(a.episodes[i].start.x, b.episodes[i].start.x);
    EXPECT_EQ(a.episodes[i].goal.theta, b.episodes[i].goal.theta);
  }
  EXPECT_NE(a.episodes[0].start.x, c.episodes[0].start.x);
}

TEST(EpisodeSampler, SmallMapsReportTheBinsTheyCannotFill) {
  SimulatorOptions so;
  so.camera.width = so.camera.height = 16;
  const World world(test::Room(4.0, 3.0), so, "room");
  EpisodeSamplerOptions o;
  o.episodes_per_bin = 5;
  o.max_starts = 50;
  const EpisodeSet s = SampleEpisodes(world, o, 1);
  EXPECT_EQ(s.per_bin[0], 5);
  EXPECT_EQ(s.per_bin[3], 0);  // nothing is 10 m away in a 4 m × 3 m room
  EXPECT_NE(s.BriefReport().find("very_hard 0"), std::string::npos);
}

}  // namespace
}  // namespace o4a::sim
