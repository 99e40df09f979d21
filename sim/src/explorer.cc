#include "o4a/sim/explorer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>
#include <future>
#include <optional>
#include <sstream>

#include "o4a/core/config.h"
#include "o4a/core/errors.h"
#include "o4a/core/threads.h"
#include "o4a/sim/pose_cover.h"

namespace o4a::sim {

bool ExplorerOptions::IsValid(std::string* why) const {
  if (steps < 2 || !(random_action_prob >= 0 && random_action_prob <= 1) ||
      !(waypoint_min_m >= 0 && waypoint_max_m > waypoint_min_m) || !(planning_margin_m >= 0) ||
      !(heading_tolerance_deg > 0) || !(wall_waypoint_prob >= 0 && wall_waypoint_prob <= 1) ||
      !(wall_band_m > 0) || !(arrival_turn_prob >= 0 && arrival_turn_prob <= 1) || coverage_candidates < 0 ||
      !(coverage_cell_m > 0)) {
    if (why)
      *why =
          "explorer: steps >= 2, random_action_prob, wall_waypoint_prob and arrival_turn_prob in [0,1], "
          "0 <= waypoint_min_m < waypoint_max_m, wall_band_m > 0, "
          "coverage_candidates >= 0, coverage_cell_m > 0";
    return false;
  }
  return true;
}

bool CollectOptions::IsValid(std::string* why) const {
  const auto fail = [why](const char* m) {
    if (why) *why = m;
    return false;
  };
  if (trajectories < 1 && !automatic.enabled) return fail("collect: at least one trajectory");
  if (automatic.enabled) {
    if (automatic.min_cover < 1) return fail("collect.auto_min_cover must be >= 1");
    if (!(automatic.thin_share > 0 && automatic.thin_share < 1))
      return fail("collect.auto_thin_share must be in (0, 1)");
    if (!(automatic.max_frames_per_m2 > 0) || !std::isfinite(automatic.max_frames_per_m2))
      return fail("collect.auto_max_frames_per_m2 must be > 0");
  }
  return explorer.IsValid(why);
}

CollectOptions CollectOptions::FromConfig(const Config& c) {
  CollectOptions o;
  if (c.GetString("collect.trajectories", "") == "auto")
    o.automatic.enabled = true;
  else
    o.trajectories = static_cast<int>(c.GetInt("collect.trajectories", o.trajectories));
  o.automatic.min_cover = static_cast<int>(c.GetInt("collect.auto_min_cover", o.automatic.min_cover));
  o.automatic.thin_share = c.GetDouble("collect.auto_thin_share", o.automatic.thin_share);
  o.automatic.max_frames_per_m2 =
      c.GetDouble("collect.auto_max_frames_per_m2", o.automatic.max_frames_per_m2);
  o.explorer.steps = static_cast<int>(c.GetInt("collect.steps", o.explorer.steps));
  o.explorer.random_action_prob = c.GetDouble("collect.random_action_prob", o.explorer.random_action_prob);
  o.explorer.waypoint_min_m = c.GetDouble("collect.waypoint_min_m", o.explorer.waypoint_min_m);
  o.explorer.waypoint_max_m = c.GetDouble("collect.waypoint_max_m", o.explorer.waypoint_max_m);
  o.explorer.planning_margin_m = c.GetDouble("collect.planning_margin_m", o.explorer.planning_margin_m);
  o.explorer.wall_waypoint_prob = c.GetDouble("collect.wall_waypoint_prob", o.explorer.wall_waypoint_prob);
  o.explorer.wall_band_m = c.GetDouble("collect.wall_band_m", o.explorer.wall_band_m);
  o.explorer.arrival_turn_prob = c.GetDouble("collect.arrival_turn_prob", o.explorer.arrival_turn_prob);
  o.explorer.coverage_candidates =
      static_cast<int>(c.GetInt("collect.coverage_candidates", o.explorer.coverage_candidates));
  o.explorer.coverage_cell_m = c.GetDouble("collect.coverage_cell_m", o.explorer.coverage_cell_m);
  std::string why;
  if (!o.IsValid(&why)) throw InputError(c.source(), "collect", why);
  return o;
}

std::string CollectSummary::BriefReport() const {
  std::ostringstream s;
  s << trajectories << " trajectories, " << frames << " frames, " << seconds << " s ("
    << (seconds > 0 ? frames / seconds : 0) << " frames/s)";
  if (!stopped_because.empty())
    s << "; stopped: " << stopped_because << " (goal poses with too few frames: " << thin_share << ")";
  return s.str();
}

NavigableSpace PlanningSpace(const World& world, const ExplorerOptions& options) {
  NavigableReport ignored;
  return ComputeNavigableSpace(world.map(), world.options().agent_radius_m + options.planning_margin_m,
                               world.map().name(), &ignored);
}

namespace {

// A navigable point (within `radius` of `near` when given); with `max_clearance`, one whose
// cell lies at most that far from a wall.
Point2 RandomNavigablePoint(const NavigableSpace& space, Rng& rng, const Point2* near, double radius,
                            double max_clearance = kUnreachable) {
  const GridGeometry& g = space.geometry;
  for (int attempt = 0; attempt < 2000; ++attempt) {
    Point2 p;
    if (near) {
      p = {near->x + rng.Uniform(-radius, radius), near->y + rng.Uniform(-radius, radius)};
    } else {
      p = {g.origin.x + rng.Uniform() * g.width * g.resolution,
           g.origin.y + rng.Uniform() * g.height * g.resolution};
    }
    int cx, cy;
    g.ToCell(p, &cx, &cy);
    if (space.IsNavigable(cx, cy) && space.clearance[g.Index(cx, cy)] <= max_clearance) return p;
  }
  if (max_clearance < kUnreachable) return RandomNavigablePoint(space, rng, near, radius);
  // Tiny spaces: scan for any navigable cell.
  for (int cy = 0; cy < g.height; ++cy)
    for (int cx = 0; cx < g.width; ++cx)
      if (space.IsNavigable(cx, cy)) return g.CellCenter(cx, cy);
  O4A_CHECK(false, "navigable space is empty");
  return {};
}

}  // namespace

TrajectoryRecord ExploreTrajectory(const World& world, const NavigableSpace& planning,
                                   const ExplorerOptions& options, Rng& rng, const CoverageGrid* covered) {
  const NavigableSpace& start_space = planning.NavigableArea() > 0 ? planning : world.space();
  GeodesicOracle planner(start_space);
  Simulator sim(world);
  if (world.options().HasNoise())  // its own draws: the exact world's bytes stay as they were
    sim.SeedActuationNoise(rng.Derive(Simulator::kActuationStream).NextU64());
  // The collection's frames so far plus this trajectory's own.
  CoverageGrid coverage = covered ? *covered : CoverageGrid(world.space().geometry, options.coverage_cell_m);
  auto least_covered = [&](auto draw) {
    Point2 best = draw();
    int best_frames = coverage.At(best);
    for (int k = 1; k < options.coverage_candidates; ++k) {
      const Point2 p = draw();
      const int frames = coverage.At(p);
      if (frames < best_frames) best = p, best_frames = frames;
    }
    return best;
  };
  const Point2 start = least_covered([&]() { return RandomNavigablePoint(start_space, rng, nullptr, 0); });
  sim.Teleport({start.x, start.y, rng.Uniform(-kPi, kPi)});

  TrajectoryRecord out;
  out.front.reserve(options.steps);
  out.back.reserve(options.steps);
  DistanceField field;
  bool have_goal = false;
  Point2 goal;
  int steps_on_goal = 0, budget = 0;
  const double tolerance = DegToRad(options.heading_tolerance_deg);

  bool turning = false, turned_here = false;
  double turn_to = 0;
  auto pick_goal = [&]() {
    const Point2 here = sim.TruePose().position();
    // Waypoints along the walls: the planning space's own cells there are few, and goals lie there too.
    const bool by_wall = options.wall_waypoint_prob > 0 && rng.Bernoulli(options.wall_waypoint_prob);
    const double max_clearance = by_wall ? start_space.agent_radius + options.wall_band_m : kUnreachable;
    turned_here = false;
    for (int attempt = 0; attempt < 20; ++attempt) {
      goal = least_covered([&]() {
        return RandomNavigablePoint(start_space, rng, &here, options.waypoint_max_m, max_clearance);
      });
      field = planner.FieldFrom(goal, options.waypoint_max_m * 1.5);
      const double d = field.At(here);
      if (d >= options.waypoint_min_m && d <= options.waypoint_max_m) break;
    }
    const double d = field.At(here);
    have_goal = std::isfinite(d);
    steps_on_goal = 0;
    budget = have_goal ? static_cast<int>(4 * d / world.options().forward_step_m) + 40 : 0;
  };

  Observation obs;
  for (int t = 0; t < options.steps; ++t) {
    const Pose2 pose = sim.TruePose();
    sim.Observe(&obs);
    out.front.push_back(obs.front);
    out.back.push_back(obs.back);
    out.poses.push_back(pose);
    if (options.SeeksCoverage()) coverage.Add(pose.position());
    if (t == options.steps - 1) {
      out.actions.push_back(kNoAction);
      break;
    }
    const bool arrived = have_goal && Distance(pose.position(), goal) < 0.3;
    if (turning && std::abs(WrapAngle(turn_to - pose.theta)) <= tolerance) {
      turning = false;
      turned_here = true;
    }
    if (arrived && !turning && !turned_here && options.arrival_turn_prob > 0 &&
        rng.Bernoulli(options.arrival_turn_prob)) {
      turning = true;  // look another way from here before going on
      turn_to = rng.Uniform(-kPi, kPi);
    }
    if (!turning && (!have_goal || arrived || steps_on_goal > budget)) pick_goal();
    ++steps_on_goal;
    Action action = Action::kRotateLeft;
    const bool forward_free = !sim.ForwardCollides(pose);
    if (rng.Bernoulli(options.random_action_prob)) {
      const int pick = static_cast<int>(rng.UniformInt(3));
      action = pick == 0 && forward_free ? Action::kForward
               : pick == 1               ? Action::kRotateLeft
                                         : Action::kRotateRight;
    } else if (turning) {
      action = WrapAngle(turn_to - pose.theta) > 0 ? Action::kRotateLeft : Action::kRotateRight;
    } else if (have_goal) {
      const Point2 next = field.NextWaypoint(pose.position());
      const double want = std::atan2(next.y - pose.y, next.x - pose.x);
      const double err = WrapAngle(want - pose.theta);
      if (std::abs(err) <= tolerance && forward_free)
        action = Action::kForward;
      else
        action = err > 0 ? Action::kRotateLeft : Action::kRotateRight;
      if (std::abs(err) <= tolerance && !forward_free) have_goal = false;  // plan again
    }
    out.actions.push_back(static_cast<std::int8_t>(action));
    sim.Step(action);
  }
  return out;
}

EnvironmentInfo MakeEnvironmentInfo(const std::string& name, const std::string& map_spec,
                                    const SimulatorOptions& options, std::uint64_t seed) {
  EnvironmentInfo info;
  info.name = name;
  info.map_spec = map_spec;
  info.image_width = options.camera.width;
  info.image_height = options.camera.height;
  info.hfov_deg = options.camera.hfov_deg;
  info.forward_step_m = options.forward_step_m;
  info.rotate_step_deg = options.rotate_step_deg;
  info.agent_radius_m = options.agent_radius_m;
  info.seed = static_cast<std::int64_t>(seed);
  return info;
}

CollectSummary CollectEnvironment(const World& world, const CollectOptions& options, std::uint64_t seed,
                                  DatasetWriter* writer, const ProgressCallback& progress) {
  std::string why;
  O4A_CHECK(options.IsValid(&why), why);
  const auto started = std::chrono::steady_clock::now();
  const NavigableSpace planning = PlanningSpace(world, options.explorer);
  const Rng base = Rng(seed).Derive(streams::kCollection);
  const int threads = ThreadsOrAllCores(options.threads);
  CollectSummary summary;
  const bool seeking = options.explorer.SeeksCoverage();
  const AutoCollection& automatic = options.automatic;
  // Auto: at most the frame budget, judged after each round (so the bytes do not depend on
  // the thread count).
  const int trajectories =
      automatic.enabled
          ? std::max(1, static_cast<int>(std::ceil(automatic.max_frames_per_m2 *
                                                   world.space().NavigableArea() / options.explorer.steps)))
          : options.trajectories;
  const int round = seeking || automatic.enabled ? kCoverageRound : trajectories;
  CoverageGrid covered(world.space().geometry, options.explorer.coverage_cell_m);  // by the rounds done
  std::optional<PoseCover> poses;  // only auto counts the goal poses' cover
  if (automatic.enabled) poses.emplace(world.space());
  const std::int64_t total = static_cast<std::int64_t>(trajectories) * options.explorer.steps;
  for (int first = 0; first < trajectories; first += round) {
    const int end = std::min(trajectories, first + round);
    const CoverageGrid before = covered;
    std::deque<std::future<TrajectoryRecord>> pending;
    int next = first;
    auto launch = [&]() {
      const int k = next++;
      pending.push_back(std::async(std::launch::async, [&, k]() {
        Rng rng = base.Derive(static_cast<std::uint64_t>(k));
        return ExploreTrajectory(world, planning, options.explorer, rng, seeking ? &before : nullptr);
      }));
    };
    while (next < end && static_cast<int>(pending.size()) < threads) launch();
    while (!pending.empty()) {
      TrajectoryRecord t = pending.front().get();
      pending.pop_front();
      if (next < end) launch();
      writer->Append(t);
      if (seeking)
        for (const Pose2& p : t.poses) covered.Add(p.position());
      if (automatic.enabled)
        for (const Pose2& p : t.poses) poses->Add(p);
      summary.frames += static_cast<std::int64_t>(t.front.size());
      ++summary.trajectories;
      if (progress && !progress(summary.frames, total, "")) {
        for (auto& f : pending) f.wait();
        throw InputError("collect", "", "cancelled");
      }
    }
    if (automatic.enabled) {
      summary.thin_share = poses->ShareBelow(automatic.min_cover);
      if (summary.thin_share < automatic.thin_share) {
        std::ostringstream why;
        why << "coverage: fewer than " << automatic.thin_share << " of the goal poses have under "
            << automatic.min_cover << " frames";
        summary.stopped_because = why.str();
        break;
      }
      if (end == trajectories)
        summary.stopped_because = "the frame budget (collect.auto_max_frames_per_m2 × area)";
    }
  }
  summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return summary;
}

}  // namespace o4a::sim
