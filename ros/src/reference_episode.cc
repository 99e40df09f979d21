// o4a_ros_reference: picks an easy episode from a dataset's own trajectories (goal frame g,
// start at the pose of frame g - n of the same trajectory, 1.2-3 m apart) on which the
// navigator, run through the C++ API on the simulator, STOPs within 0.6 m of the goal after 3
// steps or more (preferably with a turn among them), and prints it with the actions taken: the reference the
// ROS integration test must reproduce.
//
// usage: o4a_ros_reference BUNDLE MAP DATASET
// prints: far_frame F D_H / goal_frame G / start X Y THETA / goal X Y THETA / actions A1 A2 … /
// final_distance D
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include "o4a/core/config.h"
#include "o4a/core/dataset.h"
#include "o4a/learn/bundle.h"
#include "o4a/learn/models.h"
#include "o4a/navigator/navigator.h"
#include "o4a/sim/map_loader.h"
#include "o4a/sim/simulator.h"

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: %s BUNDLE MAP DATASET\n", argv[0]);
    return 2;
  }
  const std::string bundle = argv[1], map = argv[2], dataset = argv[3];
  try {
    const o4a::learn::BundleInfo info = o4a::learn::ReadBundleInfo(bundle);
    const o4a::Config config = o4a::Config::FromString(info.config_yaml, bundle + "/bundle.yaml");
    std::shared_ptr<const o4a::learn::Models> models = o4a::learn::Models::Load(bundle);
    const o4a::sim::World world(
        o4a::sim::ResolveMap(map, std::string(O4A_SOURCE_DIR) + "/maps"),
        o4a::sim::SimulatorOptions::FromConfig(config, o4a::sim::SimulatorOptions::Phase::kNavigation), map);
    const std::string env = info.geodesic_envs.at(0);
    const o4a::DatasetReader data = o4a::DatasetReader::Open(dataset);
    const int e = data.FindEnvironment(env);
    const auto poses = data.GroundTruthPoses(e);
    const auto options = o4a::nav::NavigatorOptions::FromConfig(config);
    // First an episode with a turn in it (the loop test then drives both kinds of twist), else any.
    for (const bool want_turn : {true, false})
      for (const o4a::TrajectorySpan& t : data.Trajectories(e)) {
        for (std::int64_t g = t.begin + 20; g < t.begin + t.length; g += 5) {
          for (int n = 6; n <= 14; n += 2) {
            const o4a::Pose2 start = poses[g - n], goal = poses[g];
            const double d0 = o4a::Distance(start.position(), goal.position());
            if (d0 < 1.2 || d0 > 3.0) continue;
            o4a::sim::Simulator robot(world);
            o4a::nav::Navigator navigator(o4a::nav::MakeModelsLatent(models, env), options);
            navigator.Reset(data.ReadImage(e, g, false), data.ReadImage(e, g, true));
            robot.Teleport(start);
            std::string actions;
            for (int step = 0; step < 40; ++step) {
              const o4a::Observation now = robot.Observe();
              const o4a::nav::Decision d = navigator.Act(now.front, now.back, now.scan);
              if (d.status == o4a::nav::NavStatus::kBlocked) break;
              actions += " " + std::string(o4a::ActionName(d.action));
              if (d.status != o4a::nav::NavStatus::kReached) {
                robot.Step(d.action);
                continue;
              }
              const double final_m = o4a::Distance(robot.TruePose().position(), goal.position());
              if (final_m > 0.6 || step < 3 || (want_turn && actions.find("ROTATE") == std::string::npos))
                break;
              // A goal far away in d_h from where the episode ends, one the navigator will not
              // STOP at within a few steps (the test cancels it).
              const o4a::Observation end = robot.Observe();
              const std::vector<float> x = models->Embed(end.front, end.back);
              std::int64_t far = 0;
              double far_d = -1;
              for (std::int64_t f = 0; f < data.NumFrames(e); f += 7) {
                const std::vector<float> y =
                    models->Embed(data.ReadImage(e, f, false), data.ReadImage(e, f, true));
                double d2 = 0;
                for (size_t k = 0; k < x.size(); ++k) d2 += (x[k] - y[k]) * (x[k] - y[k]);
                if (d2 > far_d) far_d = d2, far = f;
              }
              std::printf("far_frame %lld %.3f\n", static_cast<long long>(far), std::sqrt(far_d));
              std::printf(
                  "goal_frame %lld\nstart %.6f %.6f %.6f\ngoal %.6f %.6f %.6f\nactions%s\nfinal_distance "
                  "%.4f\n",
                  static_cast<long long>(g), start.x, start.y, start.theta, goal.x, goal.y, goal.theta,
                  actions.c_str(), final_m);
              return 0;
            }
          }
        }
      }
    std::fprintf(stderr, "o4a_ros_reference: no episode the navigator solves in %s\n", dataset.c_str());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "o4a_ros_reference: %s\n", e.what());
    return 2;
  }
}
