// The evaluation setup on the fake world: the method registry, the policy factory and the
// parallel episode runner, without the simulator.
#include "o4a/navigator/evaluation_setup.h"

#include <gtest/gtest.h>

#include "fake_world.h"
#include "o4a/core/atomic_write.h"
#include "o4a/core/config.h"
#include "o4a/core/errors.h"
#include "o4a/navigator/methods.h"
#include "test_util.h"

namespace o4a::nav {
namespace {

using test::FakeWorld;
using test::PoseLatent;

TEST(Methods, EveryNameParsesBackToItsMethod) {
  for (const auto& m : Methods()) {
    EXPECT_EQ(ParseMethod(m.name, "--methods"), m.method);
    EXPECT_STREQ(MethodName(m.method), m.name);
  }
  EXPECT_THROW(ParseMethod("o4b", "--methods"), InputError);
  EXPECT_THROW(ParseMethods(",", "--methods"), InputError);
  const auto list = ParseMethods("o4a,,ving_oracle", "--methods");
  ASSERT_EQ(list.size(), 2u);
  EXPECT_EQ(list[1], Method::kVingOracle);
  EXPECT_TRUE(ReadsGraph(list));
  EXPECT_FALSE(ReadsGraph({Method::kO4a, Method::kOracle, Method::kRandom}));
}

TEST(Methods, CalibrationTunesThePotentialsBalanceOnlyWithBothTermsOn) {
  const Config empty;
  EXPECT_EQ(CalibrationParameters(Method::kO4a, empty).size(), 3u);
  EXPECT_EQ(CalibrationParameters(Method::kNoRepulsor, empty).size(), 2u);
  EXPECT_EQ(CalibrationParameters(Method::kVing, empty).size(), 3u);
  EXPECT_EQ(CalibrationParameters(Method::kVingOracle, empty).size(), 2u);  // no reach probability
  EXPECT_TRUE(CalibrationParameters(Method::kOracle, empty).empty());
  EXPECT_TRUE(CalibrationParameters(Method::kRandom, empty).empty());
  EXPECT_FALSE(PotentialOptions(Method::kNoAttractor, empty).attractor);
  EXPECT_FALSE(GraphOptions(Method::kSptm, empty).weighted);
}

TEST(Methods, TunedEntriesOverrideOnlyTheirMethod) {
  const Config tuned = Config::FromString("o4a:\n  nav.stop_threshold: 2.0\n", "tuned.yaml");
  EXPECT_DOUBLE_EQ(WithTuned(Config(), tuned, Method::kO4a).GetDouble("nav.stop_threshold", 0), 2.0);
  EXPECT_FALSE(WithTuned(Config(), tuned, Method::kVing).Has("nav.stop_threshold"));
}

TEST(Methods, AMisspelledKeyInATunedFileIsAnInputError) {
  const std::string path = o4a::test::TempDir() + "/tuned.yaml";
  WriteFileAtomically(path, "o4a:\n  nav.stop_threshold: 2.0\nving:\n  nav.graph_waypoint_hops: 3\n");
  EXPECT_DOUBLE_EQ(Config::Load(path, TunedSchema()).GetDouble("o4a.nav.stop_threshold", 0), 2.0);
  WriteFileAtomically(path, "o4a:\n  nav.stop_treshold: 2.0\n");
  EXPECT_THROW(Config::Load(path, TunedSchema()), InputError);
}

EvaluationEnvironment FakeEnvironment() {
  EvaluationEnvironment e;
  e.map = e.env = "fake";
  e.make_environment = [] { return std::make_unique<FakeWorld>(); };
  e.latent = std::make_shared<PoseLatent>();
  return e;
}

TEST(EvaluationSetup, GraphMethodsWithoutAGraphAreAnInputError) {
  const EvaluationEnvironment e = FakeEnvironment();
  EXPECT_THROW(MakePolicy(Method::kVing, e, Config(), 1), InputError);
  EXPECT_THROW(MakePolicy(Method::kO4aGraph, e, Config(), 1), InputError);
  EXPECT_EQ(MakePolicy(Method::kNoRepulsor, e, Config(), 1)->name(), "no_repulsor");
  EXPECT_EQ(MakePolicy(Method::kOracle, e, Config(), 1)->name(), "oracle");
}

TEST(EvaluationSetup, ParallelEpisodesGiveTheResultsOfOneThreadInOrder) {
  const EvaluationEnvironment e = FakeEnvironment();
  std::vector<EpisodeSpec> episodes;
  for (int k = 0; k < 6; ++k) episodes.push_back({"easy", {2, 2, 0}, {2.0 + 0.5 * k, 6, 0}, 4.0});
  EpisodeOptions options;
  options.max_steps = 60;
  int calls = 0, last_done = 0;
  const auto one = RunEpisodes(e, Method::kRandom, Config(), episodes, options, 1, 7);
  const auto two = RunEpisodes(e, Method::kRandom, Config(), episodes, options, 2, 7, [&](int done, int) {
    ++calls;
    last_done = done;
  });
  EXPECT_EQ(calls, 6);
  EXPECT_EQ(last_done, 6);
  ASSERT_EQ(two.size(), episodes.size());
  for (std::size_t i = 0; i < episodes.size(); ++i) {
    EXPECT_DOUBLE_EQ(two[i].spec.goal.x, episodes[i].goal.x);
    EXPECT_EQ(two[i].steps, one[i].steps) << i;
    EXPECT_EQ(two[i].trace.size(), one[i].trace.size()) << i;
  }
  const auto oracle = RunEpisodes(e, Method::kOracle, Config(), episodes, options, 2, 7);
  for (const auto& r : oracle) EXPECT_DOUBLE_EQ(r.metrics.success, 1.0);
}

}  // namespace
}  // namespace o4a::nav
