// o4a_ros_episodes: the same sampled episodes through ROS and through the C++ API, on one
// bundle and map. Each episode runs first in-process (nav::RunEpisode on the simulator, as
// `o4a navigate eval` runs it), then through a running o4a_sim_node + o4a_navigator_node: the
// robot is teleported to the start (the sim node's `teleport` topic), the goal's views go out
// as the action's goal images, and success is judged as habitat-lab does (STOP within 1 m of
// the goal, geodesically) from the sim's odometry (its true pose). Prints one line per
// episode and the two success rates.
//
// usage: o4a_ros_episodes --bundle DIR --map MAP [--episodes-per-bin N] [--seed S] [--max-steps N]
//                         [--set key=value]…   (the same --set as the navigator node's ~set)
#include <actionlib/client/simple_action_client.h>
#include <geometry_msgs/Pose2D.h>
#include <nav_msgs/Odometry.h>
#include <o4a_ros/NavigateToImageAction.h>
#include <ros/ros.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "o4a/core/config.h"
#include "o4a/core/errors.h"
#include "o4a/learn/bundle.h"
#include "o4a/learn/models.h"
#include "o4a/navigator/evaluation.h"
#include "o4a/navigator/latent_model.h"
#include "o4a/navigator/navigator.h"
#include "o4a/ros/conversions.h"
#include "o4a/sim/episode_sampler.h"
#include "o4a/sim/map_loader.h"
#include "o4a/sim/simulator.h"

namespace {

struct Args {
  std::string bundle, map;
  int episodes_per_bin = 13, max_steps = 500;
  std::uint64_t seed = 1000;
  std::vector<std::string> set;
};

Args Parse(int argc, char** argv) {
  Args a;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string k = argv[i], v = argv[i + 1];
    if (k == "--bundle")
      a.bundle = v;
    else if (k == "--map")
      a.map = v;
    else if (k == "--episodes-per-bin")
      a.episodes_per_bin = std::stoi(v);
    else if (k == "--seed")
      a.seed = std::stoull(v);
    else if (k == "--max-steps")
      a.max_steps = std::stoi(v);
    else if (k == "--set")
      a.set.push_back(v);
    else
      throw o4a::InputError(k, "", "unknown option");
  }
  if (a.bundle.empty() || a.map.empty()) throw o4a::InputError("--bundle/--map", "", "both are required");
  if (a.episodes_per_bin < 1 || a.max_steps < 1)
    throw o4a::InputError("--episodes-per-bin/--max-steps", "", ">= 1");
  return a;
}

class RosRobot {
 public:
  explicit RosRobot(ros::NodeHandle& nh)
      : teleport_(nh.advertise<geometry_msgs::Pose2D>("teleport", 1, true)),
        odom_sub_(nh.subscribe("odom", 10, &RosRobot::OnOdom, this)),
        client_("navigate_to_image", false) {
    if (!client_.waitForServer(ros::Duration(30.0)))
      throw o4a::InputError("navigate_to_image", "", "no action server within 30 s");
  }

  // Teleports and waits until the odometry shows the new pose.
  void Teleport(const o4a::Pose2& p) {
    geometry_msgs::Pose2D m;
    m.x = p.x, m.y = p.y, m.theta = p.theta;
    teleport_.publish(m);
    for (int i = 0; i < 500; ++i) {
      if (o4a::Distance(Pose().position(), p.position()) < 1e-6 &&
          std::abs(o4a::WrapAngle(Pose().theta - p.theta)) < 1e-6)
        return;
      ros::Duration(0.01).sleep();
    }
    throw o4a::InputError("teleport", "", "the sim node did not take the start pose within 5 s");
  }

  // The goal through the action; the outcome's name, the actions of its feedback and the
  // robot's pose (odometry) when each feedback came.
  std::string Navigate(const o4a::Observation& goal, int max_steps, std::vector<std::string>* actions,
                       std::vector<o4a::Pose2>* poses) {
    o4a_ros::NavigateToImageGoal g;
    std_msgs::Header h;
    h.stamp = ros::Time::now();
    g.goal_front = o4a::ros1::ToRosImage(goal.front, h);
    g.goal_back = o4a::ros1::ToRosImage(goal.back, h);
    g.max_steps = max_steps;
    actions->clear();
    poses->clear();
    client_.sendGoal(g, {}, {}, [this, actions, poses](const o4a_ros::NavigateToImageFeedbackConstPtr& f) {
      actions->push_back(f->action_name);
      poses->push_back(Pose());
    });
    if (!client_.waitForResult(ros::Duration(600.0))) {
      client_.cancelGoal();
      return "none";
    }
    ros::Duration(0.3).sleep();  // the last step's odometry
    return client_.getResult()->outcome_name;
  }

  o4a::Pose2 Pose() {
    std::lock_guard<std::mutex> lock(mutex_);
    return pose_;
  }

 private:
  void OnOdom(const nav_msgs::Odometry& m) {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto& q = m.pose.pose.orientation;
    pose_ = {m.pose.pose.position.x, m.pose.pose.position.y, 2 * std::atan2(q.z, q.w)};
  }

  ros::Publisher teleport_;
  ros::Subscriber odom_sub_;
  actionlib::SimpleActionClient<o4a_ros::NavigateToImageAction> client_;
  std::mutex mutex_;
  o4a::Pose2 pose_;
};

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "o4a_ros_episodes", ros::init_options::AnonymousName);
  try {
    const Args args = Parse(argc, argv);
    const o4a::learn::BundleInfo info = o4a::learn::ReadBundleInfo(args.bundle);
    o4a::Config config = o4a::Config::FromString(info.config_yaml, args.bundle + "/bundle.yaml");
    for (const std::string& s : args.set) config.Set(s);
    const std::shared_ptr<const o4a::learn::Models> models = o4a::learn::Models::Load(args.bundle);
    const o4a::sim::World world(
        o4a::sim::ResolveMap(args.map, std::string(O4A_SOURCE_DIR) + "/maps"),
        o4a::sim::SimulatorOptions::FromConfig(config, o4a::sim::SimulatorOptions::Phase::kNavigation),
        args.map);
    const std::string env = info.geodesic_envs.at(0);
    const auto nav_options = o4a::nav::NavigatorOptions::FromConfig(config);
    o4a::sim::EpisodeSamplerOptions sampling;
    sampling.episodes_per_bin = args.episodes_per_bin;
    const auto episodes = o4a::sim::SampleEpisodes(world, sampling, args.seed).episodes;

    ros::NodeHandle nh;
    ros::AsyncSpinner spinner(1);
    spinner.start();
    RosRobot robot(nh);
    o4a::nav::EpisodeOptions run;
    run.max_steps = args.max_steps;
    int cpp_successes = 0, ros_successes = 0, same_actions = 0;
    for (size_t k = 0; k < episodes.size(); ++k) {
      const o4a::sim::Episode& e = episodes[k];
      const o4a::nav::EpisodeSpec spec{sampling.bins[e.bin].name, e.start, e.goal, e.geodesic_m};
      o4a::sim::Simulator sim(world);
      o4a::nav::Navigator navigator(o4a::nav::MakeModelsLatent(models, env), nav_options);
      const o4a::nav::EpisodeResult cpp = o4a::nav::RunEpisode(sim, navigator, spec, run);
      std::vector<std::string> cpp_actions;
      for (const auto& t : cpp.trace) cpp_actions.emplace_back(o4a::ActionName(t.action));

      sim.Teleport(e.goal);
      const o4a::Observation goal = sim.Observe();
      robot.Teleport(e.start);
      std::vector<std::string> ros_actions;
      std::vector<o4a::Pose2> ros_poses;
      const std::string outcome = robot.Navigate(goal, args.max_steps, &ros_actions, &ros_poses);
      const double final_m = sim.GeodesicDistance(robot.Pose().position(), e.goal.position());
      const bool ros_success = outcome == "reached" && final_m <= run.success_distance_m;
      const bool cpp_success = cpp.metrics.success > 0;
      cpp_successes += cpp_success;
      ros_successes += ros_success;
      same_actions += cpp_actions == ros_actions;
      // Where the two runs part, and the robot's pose in each there: the same pose with another
      // action points at the views, another pose at the motion.
      std::string differ = "same actions";
      if (cpp_actions != ros_actions) {
        size_t at = 0;
        while (at < cpp_actions.size() && at < ros_actions.size() && cpp_actions[at] == ros_actions[at]) ++at;
        const o4a::Pose2 c = at < cpp.trace.size() ? cpp.trace[at].pose : o4a::Pose2{};
        const o4a::Pose2 r = at < ros_poses.size() ? ros_poses[at] : o4a::Pose2{};
        char where[200];
        std::snprintf(
            where, sizeof where,
            "actions part at decision %zu: C++ at (%.2f, %.2f, %.0f deg), ROS at (%.2f, %.2f, %.0f deg)", at,
            c.x, c.y, o4a::RadToDeg(c.theta), r.x, r.y, o4a::RadToDeg(r.theta));
        differ = where;
      }
      std::printf(
          "episode %zu %s d0 %.2f | C++ %s %zu decisions | ROS %s (%s) %zu decisions, %.2f m from the goal | "
          "%s\n",
          k, spec.bin.c_str(), e.geodesic_m, cpp_success ? "success" : "failure", cpp_actions.size(),
          ros_success ? "success" : "failure", outcome.c_str(), ros_actions.size(), final_m, differ.c_str());
      std::fflush(stdout);
    }
    const double n = static_cast<double>(episodes.size());
    std::printf("episodes %zu SR C++ %.3f ROS %.3f difference %.3f; identical action sequences %d of %zu\n",
                episodes.size(), cpp_successes / n, ros_successes / n, (ros_successes - cpp_successes) / n,
                same_actions, episodes.size());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "o4a_ros_episodes: %s\n", e.what());
    return 2;
  }
  return 0;
}
