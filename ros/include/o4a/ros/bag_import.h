#pragma once
// `o4a import rosbag`: ROS 1 bags of a driven robot -> an o4a dataset (docs/FORMATS.md).
// Each bag is one trajectory of one environment (split where steps outran the camera).
// Images are resampled to the dataset's size; the motion is cut into the paper's actions
// (motion_discretisation.h) from odometry when given, else from cmd_vel; odometry is kept
// only as the audit pose. Without odometry the audit poses are dead reckoning of the
// imported actions, and the environment's map_spec says so.
#include <cstdint>
#include <string>
#include <vector>

#include "o4a/core/dataset.h"
#include "o4a/core/one4all_import.h"  // ImportSummary
#include "o4a/core/progress.h"
#include "o4a/ros/motion.h"

namespace o4a::ros1 {

struct BagImportOptions {
  std::vector<std::string> bags;
  std::string front_topic, back_topic;    // sensor_msgs/Image, both required
  std::string cmd_vel_topic, odom_topic;  // geometry_msgs/Twist, nav_msgs/Odometry: at least one
  std::string environment = "rosbag";     // the dataset's environment name
  EnvironmentInfo info;                   // image size, camera and step sizes (name/map_spec are set here)
  double cmd_vel_timeout_s = 0.5;         // a command older than this is a stop (as o4a_sim_node)
  double pair_tolerance_s = 0.05;         // front and back frames closer than this are one view
};

struct BagImportSummary {
  ImportSummary counts;
  std::string motion_source;  // "odometry" or "cmd_vel"
  std::int64_t steps = 0;     // discrete steps found
  std::int64_t splits = 0;    // states without a frame, where a trajectory was cut
  std::int64_t camera_frames = 0;
  std::string BriefReport() const;
};

BagImportSummary ImportRosbags(const BagImportOptions& options, const std::string& out_path,
                               const std::string& config_yaml, const ProgressCallback& progress);

}  // namespace o4a::ros1
