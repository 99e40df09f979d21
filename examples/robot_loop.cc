// Deploying the O4A navigator in a robot's own control loop. The navigator needs three
// things per step — two camera images and a laser scan — and a goal image pair once; it
// knows nothing of the simulator. Here the "robot" is o4a's simulator, reached only through
// the o4a::Environment interface a real robot bridge would implement.
//
// usage: o4a_robot_loop BUNDLE MAP [MAX_STEPS]
#include <cstdio>
#include <memory>
#include <string>

#include "o4a/core/config.h"
#include "o4a/learn/models.h"
#include "o4a/navigator/navigator.h"
#include "o4a/sim/episode_sampler.h"
#include "o4a/sim/map_loader.h"
#include "o4a/sim/simulator.h"

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: %s BUNDLE MAP [MAX_STEPS]\n", argv[0]);
    return 2;
  }
  const std::string bundle = argv[1], map = argv[2];
  const int max_steps = argc > 3 ? std::stoi(argv[3]) : 200;
  try {
    // 1. The trained models.
    std::shared_ptr<const o4a::learn::Models> models = o4a::learn::Models::Load(bundle);

    // 2. The robot (here: the simulator on a map), its cameras set up as the bundle was
    //    trained (the sim.* keys of the bundle's config).
    const auto sim_options =
        o4a::sim::SimulatorOptions::FromConfig(o4a::Config::FromString(models->info().config_yaml, bundle));
    const o4a::sim::World world(o4a::sim::ResolveMap(map, std::string(O4A_SOURCE_DIR) + "/maps"), sim_options,
                                map);
    o4a::sim::Simulator robot(world);

    // 3. The navigator with the paper's settings, using this environment's geodesic regressor.
    o4a::nav::Navigator navigator(o4a::nav::MakeModelsLatent(models, world.map().name()),
                                  o4a::nav::NavigatorOptions{});

    // 4. The goal: the two views at the goal pose of an "easy" episode (1.5-3 m away).
    o4a::sim::EpisodeSamplerOptions episodes;
    episodes.bins = {o4a::sim::PaperBins()[0]};
    episodes.episodes_per_bin = 1;
    const o4a::sim::Episode episode = o4a::sim::SampleEpisodes(world, episodes, 1).episodes.at(0);
    robot.Teleport(episode.goal);
    const o4a::Observation goal = robot.Observe();
    navigator.Reset(goal.front, goal.back);
    robot.Teleport(episode.start);

    // 5. The loop: observe, decide, act.
    for (int step = 0; step < max_steps; ++step) {
      const o4a::Observation now = robot.Observe();
      const o4a::nav::Decision d = navigator.Act(now.front, now.back, now.scan);
      std::printf("step %3d  %-12s d_h(goal) %6.2f  %s\n", step,
                  std::string(o4a::ActionName(d.action)).c_str(), d.goal_distance, d.why.c_str());
      if (d.status == o4a::nav::NavStatus::kReached) {
        const o4a::Pose2 p = robot.TruePose();
        std::printf("stopped at (%.2f, %.2f), %.2f m from the goal\n", p.x, p.y,
                    o4a::Distance(p.position(), episode.goal.position()));
        return 0;
      }
      robot.Step(d.action);
    }
    std::printf("no STOP within %d steps\n", max_steps);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "o4a_robot_loop: %s\n", e.what());
    return 2;
  }
}
