// o4a_wander_node: a scripted driver for recording training data (the role of a teleoperator,
// or of the paper's random-waypoint collection): it drives the paper's discrete actions as
// timed twists on cmd_vel, FORWARD while the laser shows the way ahead clear (with a
// probability, else a turn), turning the same way while it is not, and prints each action it
// sends ("action K NAME"). It stops the robot and exits after ~actions actions.
//
// Parameters (private): ~actions (200), ~seed (0), ~clearance (m ahead that must be free, 0.5),
// ~forward_probability (0.75), ~linear_speed, ~angular_speed, ~settle_time (s after each stop).
#include <geometry_msgs/Twist.h>
#include <ros/ros.h>
#include <sensor_msgs/LaserScan.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <mutex>

#include "o4a/core/rng.h"
#include "o4a/ros/motion.h"
#include "o4a/ros/params.h"

namespace {

// The nearest return within ±`half_width` of straight ahead (no scan yet: NaN).
double FreeAhead(const sensor_msgs::LaserScan& scan, double half_width) {
  if (scan.ranges.empty()) return std::numeric_limits<double>::quiet_NaN();
  double nearest = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < scan.ranges.size(); ++i) {
    const double a = o4a::WrapAngle(scan.angle_min + static_cast<double>(i) * scan.angle_increment);
    const float r = scan.ranges[i];
    if (std::abs(a) <= half_width && std::isfinite(r) && r >= scan.range_min)
      nearest = std::min(nearest, double(r));
  }
  return nearest;
}

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "o4a_wander_node");
  ros::NodeHandle nh, pnh("~");
  try {
    const int actions = pnh.param("actions", 200);
    if (actions < 1) throw o4a::InputError("~actions", "", "must be >= 1");
    const double clearance = o4a::ros1::PositiveParam(pnh, "clearance", 0.5);
    const double p_forward = pnh.param("forward_probability", 0.75);
    if (!(p_forward >= 0 && p_forward <= 1))
      throw o4a::InputError("~forward_probability", "", "must be in [0, 1]");
    o4a::ros1::MotionOptions motion;
    motion.linear_speed = o4a::ros1::PositiveParam(pnh, "linear_speed", motion.linear_speed);
    motion.angular_speed = o4a::ros1::PositiveParam(pnh, "angular_speed", motion.angular_speed);
    const double settle = pnh.param("settle_time", 0.15);
    o4a::Rng rng(static_cast<std::uint64_t>(pnh.param("seed", 0)));

    std::mutex mutex;
    sensor_msgs::LaserScan scan;
    ros::Subscriber sub =
        nh.subscribe<sensor_msgs::LaserScan>("scan", 2, [&](const sensor_msgs::LaserScanConstPtr& m) {
          std::lock_guard<std::mutex> lock(mutex);
          scan = *m;
        });
    ros::Publisher cmd = nh.advertise<geometry_msgs::Twist>("cmd_vel", 10);
    ros::AsyncSpinner spinner(1);
    spinner.start();
    const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(30.0);
    for (;;) {
      {
        std::lock_guard<std::mutex> lock(mutex);
        if (!scan.ranges.empty() && cmd.getNumSubscribers() > 0) break;
      }
      if (!ros::ok() || ros::WallTime::now() > deadline)
        throw o4a::InputError("scan", "", "no scan within 30 s");
      ros::WallDuration(0.05).sleep();
    }
    o4a::Action turn = rng.Bernoulli(0.5) ? o4a::Action::kRotateLeft : o4a::Action::kRotateRight;
    for (int k = 0; k < actions && ros::ok(); ++k) {
      double ahead;
      {
        std::lock_guard<std::mutex> lock(mutex);
        ahead = FreeAhead(scan, o4a::DegToRad(25.0));
      }
      o4a::Action a = turn;
      if (ahead > clearance && rng.Bernoulli(p_forward)) {
        a = o4a::Action::kForward;
        if (rng.Bernoulli(0.3))
          turn = rng.Bernoulli(0.5) ? o4a::Action::kRotateLeft : o4a::Action::kRotateRight;
      }
      const o4a::ros1::TimedTwist t = o4a::ros1::ActionTwist(a, motion);
      geometry_msgs::Twist twist;
      twist.linear.x = t.linear;
      twist.angular.z = t.angular;
      cmd.publish(twist);
      ros::WallDuration(t.duration_s).sleep();
      cmd.publish(geometry_msgs::Twist());
      std::printf("action %d %s\n", k, std::string(o4a::ActionName(a)).c_str());
      std::fflush(stdout);
      ros::WallDuration(settle).sleep();
    }
    cmd.publish(geometry_msgs::Twist());
    ros::WallDuration(0.3).sleep();  // the sim's last frames of the final state reach the recording
  } catch (const std::exception& e) {
    std::fprintf(stderr, "o4a_wander_node: %s\n", e.what());
    return 2;
  }
  return 0;
}
