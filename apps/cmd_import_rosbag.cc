// o4a import rosbag BAG [BAG…] --front TOPIC --back TOPIC (--cmd-vel TOPIC | --odom TOPIC) --out data.h5
#include <CLI/CLI.hpp>
#include <iostream>

#include "app_context.h"
#include "commands.h"
#include "o4a/core/errors.h"
#include "o4a/sim/explorer.h"
#include "o4a/sim/simulator.h"
#include "option_checks.h"
#ifdef O4A_WITH_ROSBAG
#include "o4a/ros/bag_import.h"
#endif

namespace o4a::app {

namespace {
struct RosbagArgs {
  std::vector<std::string> bags, set;
  std::string front, back, cmd_vel, odom, out, config, environment = "rosbag";
  int image_size = 0;
  double cmd_vel_timeout = 0.5, pair_tolerance = 0.05;
};
}  // namespace

void AddImportRosbagCommand(CLI::App& import) {
  auto args = std::make_shared<RosbagArgs>();
  auto* cmd = import.add_subcommand("rosbag",
                                    "ROS 1 bags of a driven robot: one trajectory per bag, images resampled "
                                    "to the dataset's size, the motion "
                                    "cut into the paper's actions (from --odom when given, else --cmd-vel), "
                                    "odometry kept as the audit pose "
                                    "only, frames where the robot stood still dropped");
  cmd->add_option("bags", args->bags, "Bag files (each one trajectory)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--front", args->front, "Front camera topic (sensor_msgs/Image)")->required();
  cmd->add_option("--back", args->back, "Back camera topic (sensor_msgs/Image)")->required();
  cmd->add_option("--cmd-vel", args->cmd_vel, "Velocity commands (geometry_msgs/Twist or TwistStamped)");
  cmd->add_option(
      "--odom", args->odom,
      "Odometry (nav_msgs/Odometry): the actions come from it, and it is the audit pose; without it "
      "the audit poses are dead reckoning");
  cmd->add_option("--out", args->out, "Output HDF5 dataset")->required();
  cmd->add_option("--env", args->environment, "Environment name in the dataset");
  cmd->add_option("--image-size", args->image_size, "Square view size in pixels (default: config, 64)")
      ->check(PositiveCount());
  cmd->add_option("--cmd-vel-timeout", args->cmd_vel_timeout, "A command older than this (s) is a stop")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--pair-tolerance", args->pair_tolerance,
                  "Front and back frames this close (s) are one view")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--config", args->config, "Config YAML: camera and step sizes (default configs/demo.yaml)");
  cmd->add_option("--set", args->set, "Override a config key: key=value (repeatable)");
  cmd->callback([args] {
#ifdef O4A_WITH_ROSBAG
    Config config = LoadConfig(args->config, args->set);
    SetImageSize(&config, args->image_size);
    ros1::BagImportOptions o;
    o.bags = args->bags;
    o.front_topic = args->front;
    o.back_topic = args->back;
    o.cmd_vel_topic = args->cmd_vel;
    o.odom_topic = args->odom;
    o.environment = args->environment;
    o.info = sim::MakeEnvironmentInfo(args->environment, "", sim::SimulatorOptions::FromConfig(config), 0);
    o.cmd_vel_timeout_s = args->cmd_vel_timeout;
    o.pair_tolerance_s = args->pair_tolerance;
    EnsureParentDir(args->out);
    ProgressBar bar("import", std::cerr, IsTerminal(std::cerr));
    const auto summary = ros1::ImportRosbags(o, args->out, config.ToYaml(), bar.AsCallback());
    bar.Finish();
    std::cout << "imported " << summary.BriefReport() << " into " << args->out << "\n";
#else
    throw InputError(
        "import rosbag", "",
        "this o4a was built without ROS 1's rosbag_storage (./run installs librosbag-storage-dev; "
        "rebuild)");
#endif
  });
}

}  // namespace o4a::app
