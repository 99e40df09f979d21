// The simulator's noise. Actuation: the executed motion follows the LoCoBot model it cites, walls stop a
// FORWARD, and the draws are reproducible; the dataset keeps the commanded action. Laser: range noise
// of its σ and dropped beams at their rate. Cameras: another light, and per-frame exposure, white
// balance and noise.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "o4a/core/config.h"
#include "o4a/core/errors.h"
#include "o4a/sim/actuation_noise.h"
#include "o4a/sim/explorer.h"
#include "o4a/sim/map_loader.h"
#include "o4a/sim/moved_furniture.h"
#include "o4a/sim/simulator.h"
#include "sim/sim_test_util.h"
#include "test_util.h"

namespace o4a::sim {
namespace {

struct Moments {
  double mean = 0, sd = 0, min = 1e300, max = -1e300;
};
Moments Of(const std::vector<double>& v) {
  Moments m;
  for (double x : v) m.mean += x, m.min = std::min(m.min, x), m.max = std::max(m.max, x);
  m.mean /= v.size();
  for (double x : v) m.sd += (x - m.mean) * (x - m.mean);
  m.sd = std::sqrt(m.sd / (v.size() - 1));
  return m;
}

TEST(ActuationNoise, ExecutedMotionFollowsTheLocobotModel) {
  using N = LocobotNoise;
  const double step = 0.25, rot = DegToRad(15.0);
  Rng rng(1);
  std::vector<double> along, across, turn, left, right;
  for (int i = 0; i < 40000; ++i) {
    const ExecutedMotion f = DrawExecutedMotion(Action::kForward, step, rot, 1.0, rng);
    along.push_back(f.along - step), across.push_back(f.across), turn.push_back(f.turn);
    left.push_back(DrawExecutedMotion(Action::kRotateLeft, step, rot, 1.0, rng).turn - rot);
    right.push_back(-DrawExecutedMotion(Action::kRotateRight, step, rot, 1.0, rng).turn - rot);
  }
  // A normal truncated at ±3σ keeps its mean and 98.6 % of its σ.
  const auto expect_model = [](const std::vector<double>& v, double mean, double variance, const char* what) {
    const Moments m = Of(v);
    const double sigma = std::sqrt(variance);
    EXPECT_NEAR(m.mean, mean, 0.02 * sigma) << what;
    EXPECT_NEAR(m.sd, 0.986 * sigma, 0.02 * sigma) << what;
    EXPECT_GE(m.min, mean - 3 * sigma - 1e-12) << what;
    EXPECT_LE(m.max, mean + 3 * sigma + 1e-12) << what;
  };
  expect_model(along, N::kForwardAlongMean, N::kForwardAlongVar, "FORWARD along");
  expect_model(across, N::kForwardAcrossMean, N::kForwardAcrossVar, "FORWARD across");
  expect_model(turn, N::kForwardTurnMean, N::kForwardTurnVar, "FORWARD turn");
  // A turn overshoots on average, in its own direction, and never undoes more than 95 % of itself.
  for (const auto* v : {&left, &right}) {
    const Moments m = Of(*v);
    EXPECT_GT(m.mean, N::kTurnTurnMean);  // the lower cut at -0.95 step raises the mean
    EXPECT_LT(m.mean, N::kTurnTurnMean + 0.2 * std::sqrt(N::kTurnTurnVar));
    EXPECT_GE(m.min, -0.95 * rot - 1e-12);
  }
  // Scale 0.5 halves the noise.
  Rng again(2);
  std::vector<double> half;
  for (int i = 0; i < 40000; ++i)
    half.push_back(DrawExecutedMotion(Action::kForward, step, rot, 0.5, again).along - step);
  EXPECT_NEAR(Of(half).sd, 0.5 * Of(along).sd, 0.03 * Of(along).sd);
  EXPECT_EQ(DrawExecutedMotion(Action::kStop, step, rot, 1.0, rng).along, 0.0);
}

TEST(ActuationNoise, TheNoisySimulatorIsReproducibleAndWallsStillStopIt) {
  SimulatorOptions o;
  o.actuation_noise_scale = 1.0;
  const World world(test::Room(6.0, 4.0), o, "room");
  Simulator a(world), b(world), c(world);
  a.SeedActuationNoise(7), b.SeedActuationNoise(7), c.SeedActuationNoise(8);
  for (Simulator* s : {&a, &b, &c}) s->Teleport({2.0, 2.0, 0.0});
  for (int i = 0; i < 6; ++i)
    for (Simulator* s : {&a, &b, &c}) s->Step(i % 3 == 2 ? Action::kRotateLeft : Action::kForward);
  EXPECT_EQ(a.TruePose().x, b.TruePose().x);
  EXPECT_EQ(a.TruePose().theta, b.TruePose().theta);
  EXPECT_NE(a.TruePose().x, c.TruePose().x);
  // Not where the exact simulator would be, but near it (4 FORWARDs and 2 turns).
  EXPECT_GT(std::abs(a.TruePose().theta - DegToRad(30)), 1e-6);
  EXPECT_LT(std::abs(a.TruePose().theta - DegToRad(30)), DegToRad(30));
  // Facing a wall 0.1 m away: every FORWARD collides and leaves the robot where it was.
  a.Teleport({5.85, 2.0, 0.0});
  for (int i = 0; i < 20; ++i) {
    EXPECT_TRUE(a.Step(Action::kForward).collided);
    EXPECT_EQ(a.TruePose().x, 5.85);
  }
}

TEST(Sliding, AForwardIntoAWallAtAnAngleMovesAlongItAndStillCollides) {
  SimulatorOptions o;
  o.allow_sliding = true;
  const World sliding(test::Room(6.0, 4.0), o, "room"),
      stopping(test::Room(6.0, 4.0), SimulatorOptions{}, "room");
  Simulator a(sliding), b(stopping);
  // 0.2 m from the east wall (x = 6; the disc touches at 5.82), heading 45° into it.
  for (Simulator* s : {&a, &b}) s->Teleport({5.75, 2.0, DegToRad(45)});
  EXPECT_TRUE(b.Step(Action::kForward).collided);
  EXPECT_EQ(b.TruePose().x, 5.75);
  EXPECT_EQ(b.TruePose().y, 2.0);
  EXPECT_TRUE(a.Step(Action::kForward).collided);
  EXPECT_GT(a.TruePose().y - 2.0, 0.15);         // mostly along the wall: 0.25 sin 45° = 0.18 at least
  EXPECT_LT(a.TruePose().y - 2.0, 0.25);         // never more than the step
  EXPECT_LE(a.TruePose().x, 6.0 - 0.18 + 0.05);  // not into the wall
  EXPECT_TRUE(sliding.space().Fits(a.TruePose().position()));
  // Head on, there is nothing to slide along.
  a.Teleport({5.75, 2.0, 0.0});
  EXPECT_TRUE(a.Step(Action::kForward).collided);
  EXPECT_NEAR(a.TruePose().y, 2.0, 0.02);
  EXPECT_LT(a.TruePose().x, 5.85);
}

double MeanGrey(const Image& im) {
  double sum = 0;
  for (std::uint8_t c : im.rgb) sum += c;
  return sum / im.rgb.size();
}

TEST(Lighting, AnotherTimeOfDayChangesThePixelsAndNotTheGeometry) {
  SimulatorOptions day, dusk, turned;
  dusk.camera.light_intensity = 0.6;
  turned.camera.light_direction_deg = 70;
  const World a(test::Room(6.0, 4.0), day, "room"), b(test::Room(6.0, 4.0), dusk, "room"),
      c(test::Room(6.0, 4.0), turned, "room");
  Simulator sa(a), sb(b), sc(c);
  for (Simulator* s : {&sa, &sb, &sc}) s->Teleport({2.0, 1.5, DegToRad(30)});
  const Observation oa = sa.Observe(), ob = sb.Observe(), oc = sc.Observe();
  EXPECT_NEAR(MeanGrey(ob.front) / MeanGrey(oa.front), 0.6, 0.03);  // dimmer by the intensity
  EXPECT_NE(oa.front.rgb, oc.front.rgb);                            // walls shaded otherwise
  EXPECT_EQ(oa.scan.ranges, ob.scan.ranges);                        // the same room
}

TEST(Lighting, NavigationSeesItsOwnTimeOfDayAndCollectionTheConfiguredOne) {
  const Config c = Config::FromString(
      "sim:\n  light_intensity: 0.8\n  light_direction_deg: 10\n  navigation_light_gain: 0.5\n"
      "  navigation_light_turn_deg: 60\n",
      "t");
  const auto collection = SimulatorOptions::FromConfig(c);
  const auto navigation = SimulatorOptions::FromConfig(c, SimulatorOptions::Phase::kNavigation);
  EXPECT_DOUBLE_EQ(collection.camera.light_intensity, 0.8);
  EXPECT_DOUBLE_EQ(collection.camera.light_direction_deg, 10);
  EXPECT_DOUBLE_EQ(navigation.camera.light_intensity, 0.4);
  EXPECT_DOUBLE_EQ(navigation.camera.light_direction_deg, 70);
  const auto same =
      SimulatorOptions::FromConfig(Config::FromString("{}", "t"), SimulatorOptions::Phase::kNavigation);
  EXPECT_DOUBLE_EQ(same.camera.light_intensity, 1.0);
  EXPECT_DOUBLE_EQ(same.camera.light_direction_deg, 0.0);
  EXPECT_THROW(SimulatorOptions::FromConfig(Config::FromString("sim:\n  navigation_light_gain: 0\n", "t")),
               InputError);
}

TEST(CameraEffects, ExposureWhiteBalanceAndNoiseVaryPerFrameAndReproducePerEpisode) {
  SimulatorOptions exact_options, noisy_options;
  noisy_options.camera_exposure_sigma = 0.1;
  noisy_options.camera_white_balance_sigma = 0.03;
  noisy_options.camera_noise_sigma = 3.0;
  const World exact_world(test::Room(6.0, 4.0), exact_options, "room"),
      noisy_world(test::Room(6.0, 4.0), noisy_options, "room");
  Simulator exact(exact_world), noisy(noisy_world);
  exact.Teleport({2.0, 1.5, 0.4});
  noisy.Teleport({2.0, 1.5, 0.4});
  noisy.BeginEpisode(9);
  const double truth = MeanGrey(exact.Observe().front);
  std::vector<double> log_gain;
  for (int i = 0; i < 400; ++i) log_gain.push_back(std::log(MeanGrey(noisy.Observe().front) / truth));
  const Moments m = Of(log_gain);
  EXPECT_NEAR(m.mean, 0.0, 0.02);
  // Exposure and the channels' mean gain, less what clipping at 255 takes: about 0.1.
  EXPECT_GT(m.sd, 0.08);
  EXPECT_LT(m.sd, 0.12);
  noisy.BeginEpisode(9);
  const Image first = noisy.Observe().front;
  noisy.BeginEpisode(9);
  EXPECT_EQ(first.rgb, noisy.Observe().front.rgb);
  EXPECT_NE(first.rgb, exact.Observe().front.rgb);
}

TEST(MovedFurniture, RemovesSmallIslandsAddsBoxesAndKeepsThePlanOneRegion) {
  const OccupancyMap before = LoadMapServerYaml(std::string(O4A_SOURCE_DIR) + "/maps/gallery.yaml");
  NavigableReport r0;
  ComputeNavigableSpace(before, 0.18, "gallery", &r0);
  for (const int k : {3, 6}) {
    FurnitureChanges changes;
    const OccupancyMap after = MoveFurniture(before, k, 0.18, 1000, &changes);
    EXPECT_EQ(changes.added, k);
    EXPECT_GE(changes.removed, 1) << "the gallery has small islands to take away";
    EXPECT_LE(changes.removed, k);
    EXPECT_NE(after.cells(), before.cells());
    EXPECT_EQ(after.name(), before.name());
    NavigableReport r;
    ComputeNavigableSpace(after, 0.18, "gallery", &r);
    EXPECT_LT(r.dropped_area_m2, r0.dropped_area_m2 + 0.5) << "a box closed off part of the plan";
    // Reproducible from the seed, different for another.
    EXPECT_EQ(MoveFurniture(before, k, 0.18, 1000, nullptr).cells(), after.cells());
    EXPECT_NE(MoveFurniture(before, k, 0.18, 1001, nullptr).cells(), after.cells());
  }
}

// A box must not repaint the building: the rooms (walls' and floors' looks) stay those of the map as
// collected, where the eroded free space a box splits would otherwise number its rooms anew.
TEST(MovedFurniture, TheRoomsKeepTheirLooksAroundTheMovedObstacles) {
  auto before = std::make_shared<const OccupancyMap>(
      LoadMapServerYaml(std::string(O4A_SOURCE_DIR) + "/maps/apartment.yaml"));
  const SimulatorOptions o;
  const World collected(*before, o, "apartment");
  const World moved(MoveFurniture(*before, 6, 0.18, 1000, nullptr), o, "apartment", before);
  const auto &was = collected.renderer().room_labels(), &is = moved.renderer().room_labels();
  std::int64_t both_free = 0, relabelled = 0;
  for (size_t i = 0; i < was.size(); ++i)
    if (before->cells()[i] == Cell::kFree && moved.map().cells()[i] == Cell::kFree) {
      ++both_free;
      relabelled += was[i] != is[i];
    }
  EXPECT_GT(both_free, 1000);
  EXPECT_EQ(relabelled, 0);
  EXPECT_EQ(moved.renderer().num_rooms(), collected.renderer().num_rooms());
}

TEST(LaserNoise, RangesScatterByTheirSigmaAndDroppedBeamsReturnNothing) {
  SimulatorOptions exact_options, noisy_options;
  noisy_options.scan_range_noise_m = 0.02;
  noisy_options.scan_dropout_prob = 0.1;
  const World exact_world(test::Room(6.0, 4.0), exact_options, "room"),
      noisy_world(test::Room(6.0, 4.0), noisy_options, "room");
  Simulator exact(exact_world), noisy(noisy_world);
  exact.Teleport({3.0, 2.0, 0.3});
  noisy.Teleport({3.0, 2.0, 0.3});
  noisy.BeginEpisode(4);
  const LaserScan truth = exact.Observe().scan;
  std::vector<double> errors;
  int dropped = 0, beams = 0;
  for (int frame = 0; frame < 200; ++frame) {
    const LaserScan s = noisy.Observe().scan;
    ASSERT_EQ(s.ranges.size(), truth.ranges.size());
    for (size_t i = 0; i < s.ranges.size(); ++i) {
      if (truth.ranges[i] >= truth.range_max) continue;  // no wall in range: nothing to perturb
      ++beams;
      if (s.ranges[i] >= s.range_max) {
        ++dropped;
        continue;
      }
      errors.push_back(s.ranges[i] - truth.ranges[i]);
    }
  }
  EXPECT_NEAR(static_cast<double>(dropped) / beams, 0.1, 0.01);
  const Moments m = Of(errors);
  EXPECT_NEAR(m.mean, 0.0, 0.001);
  EXPECT_NEAR(m.sd, 0.02, 0.001);
  // Reseeding the episode gives the same scans.
  noisy.BeginEpisode(4);
  const LaserScan a = noisy.Observe().scan;
  noisy.BeginEpisode(4);
  EXPECT_EQ(a.ranges, noisy.Observe().scan.ranges);
}

TEST(ActuationNoise, ACollectionRecordsTheCommandedActionsReproducibly) {
  SimulatorOptions o;
  o.camera.width = o.camera.height = 16;
  o.actuation_noise_scale = 1.0;
  const World world(LoadMapServerYaml(std::string(O4A_SOURCE_DIR) + "/maps/lab_scan.yaml"), o, "lab_scan");
  const NavigableSpace planning = PlanningSpace(world, ExplorerOptions{});
  ExplorerOptions e;
  e.steps = 200;
  Rng r1(3), r2(3);
  const TrajectoryRecord t1 = ExploreTrajectory(world, planning, e, r1),
                         t2 = ExploreTrajectory(world, planning, e, r2);
  ASSERT_EQ(t1.actions, t2.actions);
  for (size_t i = 0; i < t1.poses.size(); ++i) EXPECT_EQ(t1.poses[i].x, t2.poses[i].x);
  // The poses follow the executed motion: a FORWARD that moved did not move exactly 0.25 m.
  int forwards = 0, exact = 0;
  for (size_t i = 0; i + 1 < t1.poses.size(); ++i) {
    if (t1.actions[i] != static_cast<std::int8_t>(Action::kForward)) continue;
    const double d = Distance(t1.poses[i].position(), t1.poses[i + 1].position());
    if (d == 0) continue;  // blocked
    ++forwards;
    exact += std::abs(d - 0.25) < 1e-9;
  }
  EXPECT_GT(forwards, 20);
  EXPECT_EQ(exact, 0);
}

}  // namespace
}  // namespace o4a::sim
