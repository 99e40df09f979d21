#include "o4a/sim/explorer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "o4a/sim/map_loader.h"
#include "sim/sim_test_util.h"
#include "test_util.h"

namespace o4a::sim {
namespace {

SimulatorOptions Tiny() {
  SimulatorOptions o;
  o.camera.width = 16;
  o.camera.height = 16;
  return o;
}

CollectOptions SmallCollect(int threads) {
  CollectOptions c;
  c.trajectories = 3;
  c.explorer.steps = 40;
  c.threads = threads;
  return c;
}

std::string Collect(const World& world, const std::string& path, std::uint64_t seed,
                    const CollectOptions& options) {
  DatasetWriter w(path, "");
  EnvironmentInfo info;
  info.name = "env";
  info.map_spec = "test";
  info.image_width = 16;
  info.image_height = 16;
  w.BeginEnvironment(info);
  CollectEnvironment(world, options, seed, &w, nullptr);
  w.EndEnvironment();
  w.Finish();
  return path;
}

CollectSummary CollectInto(const World& world, const std::string& path, const CollectOptions& options) {
  DatasetWriter w(path, "");
  EnvironmentInfo info;
  info.name = "env";
  info.image_width = info.image_height = 16;
  w.BeginEnvironment(info);
  const CollectSummary s = CollectEnvironment(world, options, 5, &w, nullptr);
  w.EndEnvironment();
  w.Finish();
  return s;
}

TEST(Explorer, AutoCollectionStopsOnCoverageOrOnItsBudget) {
  const World world(LoadMapServerYaml(std::string(O4A_SOURCE_DIR) + "/maps/lab_scan.yaml"), Tiny(),
                    "lab_scan");
  CollectOptions o = SmallCollect(2);
  o.explorer.steps = 300;
  o.automatic.enabled = true;
  o.automatic.min_cover = 2;
  o.automatic.thin_share = 0.2;  // an easy bar: reached within the budget
  const std::string dir = test::TempDir();
  const CollectSummary covered = CollectInto(world, dir + "/a.h5", o);
  EXPECT_NE(covered.stopped_because.find("coverage"), std::string::npos) << covered.BriefReport();
  EXPECT_LT(covered.thin_share, 0.2);
  EXPECT_EQ(covered.trajectories % kCoverageRound, 0);  // judged after whole rounds
  // The same with one thread: the same bytes.
  CollectOptions one = o;
  one.threads = 1;
  EXPECT_EQ(CollectInto(world, dir + "/b.h5", one).frames, covered.frames);
  const DatasetReader a = DatasetReader::Open(dir + "/a.h5"), b = DatasetReader::Open(dir + "/b.h5");
  EXPECT_EQ(a.Actions(0), b.Actions(0));
  // A bar out of reach ends at the frame budget: 20 frames a m² of the navigable space.
  o.automatic.thin_share = 1e-9;
  o.automatic.max_frames_per_m2 = 20;
  const CollectSummary budget = CollectInto(world, dir + "/c.h5", o);
  EXPECT_NE(budget.stopped_because.find("budget"), std::string::npos) << budget.BriefReport();
  EXPECT_EQ(budget.trajectories,
            static_cast<std::int64_t>(std::ceil(20 * world.space().NavigableArea() / 300)));
  EXPECT_GT(budget.thin_share, 0.0);
}

TEST(Explorer, DefaultOptionsAreValid) {
  std::string why;
  EXPECT_TRUE(ExplorerOptions{}.IsValid(&why)) << why;
  EXPECT_TRUE(CollectOptions{}.IsValid(&why)) << why;
}

TEST(Explorer, SameSeedSameBytesWhateverTheThreadCount) {
  const World world(LoadMapServerYaml(std::string(O4A_SOURCE_DIR) + "/maps/apartment.yaml"), Tiny(),
                    "apartment");
  const std::string dir = test::TempDir();
  const DatasetReader a = DatasetReader::Open(Collect(world, dir + "/a.h5", 11, SmallCollect(1)));
  const DatasetReader b = DatasetReader::Open(Collect(world, dir + "/b.h5", 11, SmallCollect(2)));
  const DatasetReader c = DatasetReader::Open(Collect(world, dir + "/c.h5", 12, SmallCollect(2)));
  ASSERT_EQ(a.NumFrames(0), 120);
  EXPECT_EQ(a.Actions(0), b.Actions(0));
  std::vector<std::uint8_t> fa(120 * 16 * 16 * 3), fb(fa.size()), fc(fa.size());
  a.ReadFrames(0, 0, 120, fa.data(), nullptr);
  b.ReadFrames(0, 0, 120, fb.data(), nullptr);
  c.ReadFrames(0, 0, 120, fc.data(), nullptr);
  EXPECT_EQ(fa, fb);
  EXPECT_NE(fa, fc);
}

TEST(Explorer, CoverageSeekingGivesTheSameBytesWhateverTheThreadCount) {
  const World world(LoadMapServerYaml(std::string(O4A_SOURCE_DIR) + "/maps/apartment.yaml"), Tiny(),
                    "apartment");
  CollectOptions one = SmallCollect(1);
  one.trajectories = kCoverageRound + 2;  // a second round, which sees the first
  one.explorer.coverage_candidates = 8;
  CollectOptions two = one;
  two.threads = 2;
  const std::string dir = test::TempDir();
  const DatasetReader a = DatasetReader::Open(Collect(world, dir + "/a.h5", 11, one));
  const DatasetReader b = DatasetReader::Open(Collect(world, dir + "/b.h5", 11, two));
  const DatasetReader plain = DatasetReader::Open(Collect(world, dir + "/p.h5", 11, SmallCollect(1)));
  ASSERT_EQ(a.Trajectories(0).size(), static_cast<size_t>(kCoverageRound + 2));
  EXPECT_EQ(a.Actions(0), b.Actions(0));
  const std::vector<Pose2> pa = a.GroundTruthPoses(0), pb = b.GroundTruthPoses(0),
                           pp = plain.GroundTruthPoses(0);
  ASSERT_EQ(pa.size(), pb.size());
  for (size_t i = 0; i < pa.size(); ++i) ASSERT_EQ(Distance(pa[i].position(), pb[i].position()), 0.0) << i;
  int moved = 0;  // seeking draws other waypoints (the first start is the same: nothing is covered yet)
  for (size_t i = 0; i < pp.size(); ++i) moved += Distance(pa[i].position(), pp[i].position()) > 0;
  EXPECT_GT(moved, 10);
}

// Share of the navigable places (every 0.5 m) with no frame of `poses` within 0.5 m.
double UncoveredShare(const World& world, const std::vector<Pose2>& poses) {
  const NavigableSpace& space = world.space();
  const GridGeometry& g = space.geometry;
  int places = 0, empty = 0;
  for (int cy = 5; cy < g.height; cy += 10)
    for (int cx = 5; cx < g.width; cx += 10) {
      if (!space.IsNavigable(cx, cy)) continue;
      const Point2 c = g.CellCenter(cx, cy);
      bool seen = false;
      for (const Pose2& p : poses) seen = seen || Distance(p.position(), c) < 0.5;
      ++places;
      empty += !seen;
    }
  return static_cast<double>(empty) / places;
}

TEST(Explorer, CoverageSeekingLeavesFewerPlacesUnseen) {
  const World world(LoadMapServerYaml(std::string(O4A_SOURCE_DIR) + "/maps/office_loop.yaml"), Tiny(),
                    "office_loop");
  CollectOptions plain;
  plain.trajectories = 16;
  plain.explorer.steps = 150;
  CollectOptions seeking = plain;
  seeking.explorer.coverage_candidates = 4;
  const std::string dir = test::TempDir();
  double before = 0, after = 0;
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    before += UncoveredShare(
        world, DatasetReader::Open(Collect(world, dir + "/p.h5", seed, plain)).GroundTruthPoses(0));
    after += UncoveredShare(
        world, DatasetReader::Open(Collect(world, dir + "/s.h5", seed, seeking)).GroundTruthPoses(0));
  }
  EXPECT_LT(after, 0.8 * before) << before << " -> " << after;

  CollectOptions bad = plain;
  bad.explorer.coverage_cell_m = 0;
  std::string why;
  EXPECT_FALSE(bad.IsValid(&why));
  EXPECT_NE(why.find("coverage_cell_m"), std::string::npos) << why;
}

TEST(Explorer, PosesFollowTheRecordedActionsWithoutCollisions) {
  const World world(LoadMapServerYaml(std::string(O4A_SOURCE_DIR) + "/maps/apartment.yaml"), Tiny(),
                    "apartment");
  const NavigableSpace planning = PlanningSpace(world, ExplorerOptions{});
  ExplorerOptions o;
  o.steps = 300;
  Rng rng(3);
  const TrajectoryRecord t = ExploreTrajectory(world, planning, o, rng);
  ASSERT_EQ(t.poses.size(), 300u);
  std::set<int> used;
  double travelled = 0;
  for (size_t i = 0; i + 1 < t.poses.size(); ++i) {
    const Pose2 &p = t.poses[i], &q = t.poses[i + 1];
    used.insert(t.actions[i]);
    const double moved = Distance(p.position(), q.position());
    const double turned = WrapAngle(q.theta - p.theta);
    switch (static_cast<Action>(t.actions[i])) {
      case Action::kForward:
        EXPECT_NEAR(moved, 0.25, 1e-9) << i;  // never a blocked FORWARD
        EXPECT_NEAR(turned, 0.0, 1e-12);
        break;
      case Action::kRotateLeft:
        EXPECT_NEAR(turned, DegToRad(15), 1e-9);
        break;
      case Action::kRotateRight:
        EXPECT_NEAR(turned, -DegToRad(15), 1e-9);
        break;
      default:
        ADD_FAILURE() << "unexpected action " << int(t.actions[i]);
    }
    travelled += moved;
    EXPECT_TRUE(world.space().Fits(q.position())) << i;
  }
  EXPECT_EQ(t.actions.back(), kNoAction);
  EXPECT_EQ(used.size(), 3u);
  EXPECT_GT(travelled, 15.0);  // it explores rather than spinning in place
}

// Fraction of frames, over a few trajectories, whose position lies within `band` of a wall.
double NearWallFraction(const World& world, const ExplorerOptions& o, double band) {
  const NavigableSpace planning = PlanningSpace(world, o);
  const GridGeometry& g = world.space().geometry;
  int near = 0, total = 0;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    Rng rng(seed);
    for (const Pose2& p : ExploreTrajectory(world, planning, o, rng).poses) {
      int cx, cy;
      g.ToCell(p.position(), &cx, &cy);
      near += world.space().clearance[g.Index(cx, cy)] < band;
      ++total;
    }
  }
  return static_cast<double>(near) / total;
}

TEST(Explorer, WallWaypointsAndArrivalTurnsCoverTheWalls) {
  const World world(LoadMapServerYaml(std::string(O4A_SOURCE_DIR) + "/maps/apartment.yaml"), Tiny(),
                    "apartment");
  ExplorerOptions plain;
  plain.steps = 300;
  ExplorerOptions seeking = plain;
  seeking.wall_waypoint_prob = 1.0;
  seeking.arrival_turn_prob = 1.0;
  const double before = NearWallFraction(world, plain, 0.45), after = NearWallFraction(world, seeking, 0.45);
  EXPECT_GT(after, 1.5 * before) << before << " -> " << after;
  EXPECT_GT(after, 0.3);

  ExplorerOptions bad = plain;
  bad.arrival_turn_prob = 1.5;
  std::string why;
  EXPECT_FALSE(bad.IsValid(&why));
  EXPECT_NE(why.find("arrival_turn_prob"), std::string::npos) << why;
}

}  // namespace
}  // namespace o4a::sim
