// o4a_sim_node: the built-in simulator as a ROS robot. Subscribes cmd_vel and integrates it
// into the paper's discrete steps (o4a::ros1::TwistIntegrator: FORWARD 0.25 m, turns 15°,
// collisions as the simulator has them), and publishes front/back images, the scan,
// odometry (the simulator's true pose: perfect odometry) and tf odom -> base_link.
//
// Parameters (private): ~map, ~maps_dir, ~bundle or ~config (the sim.* keys: cameras as the
// bundle was trained), ~start_x, ~start_y, ~start_theta (rad; default: a sampled start),
// ~seed, ~sensor_rate (Hz), ~control_rate (Hz), ~cmd_vel_timeout (s), frame ids, and
// ~record: a bag path to record what the robot sees and is told (images, scan, odometry,
// cmd_vel) into, the input of `o4a import rosbag`. The bag is written as PATH.active and
// renamed to PATH when the node shuts down, so a bag under its name is complete.
// `teleport` (geometry_msgs/Pose2D, map frame) puts the robot at a pose, for evaluations that
// run many episodes through one node (o4a_ros_episodes).
#include <geometry_msgs/Pose2D.h>
#include <geometry_msgs/TransformStamped.h>
#include <geometry_msgs/Twist.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <tf2_ros/static_transform_broadcaster.h>
#include <tf2_ros/transform_broadcaster.h>
#ifdef O4A_WITH_ROSBAG
#include <rosbag/bag.h>
#endif

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "o4a/core/config.h"
#include "o4a/learn/bundle.h"
#include "o4a/ros/conversions.h"
#include "o4a/ros/motion.h"
#include "o4a/ros/params.h"
#include "o4a/sim/episode_sampler.h"
#include "o4a/sim/map_loader.h"
#include "o4a/sim/simulator.h"

namespace {

geometry_msgs::Quaternion Yaw(double theta) {
  geometry_msgs::Quaternion q;
  q.z = std::sin(theta / 2);
  q.w = std::cos(theta / 2);
  return q;
}

class SimNode {
 public:
  SimNode(ros::NodeHandle nh, ros::NodeHandle pnh) : nh_(nh) {
    const std::string maps_dir = pnh.param<std::string>("maps_dir", std::string(O4A_SOURCE_DIR) + "/maps");
    const std::string map = pnh.param<std::string>("map", o4a::sim::DefaultMapName(maps_dir));
    const std::string bundle = pnh.param<std::string>("bundle", "");
    const std::string config = pnh.param<std::string>("config", "");
    const o4a::Config c =
        !bundle.empty()  ? o4a::Config::FromString(o4a::learn::ReadBundleInfo(bundle).config_yaml, bundle)
        : config.empty() ? o4a::Config::FromString("{}", "defaults")
                         : o4a::Config::Load(config);
    // With a bundle the node serves its navigator, under the navigation's light.
    const auto options = o4a::sim::SimulatorOptions::FromConfig(
        c, bundle.empty() ? o4a::sim::SimulatorOptions::Phase::kCollection
                          : o4a::sim::SimulatorOptions::Phase::kNavigation);
    world_ = std::make_unique<o4a::sim::World>(o4a::sim::ResolveMap(map, maps_dir), options, map);
    sim_ = std::make_unique<o4a::sim::Simulator>(*world_);
    o4a::ros1::MotionOptions motion;
    motion.forward_step_m = options.forward_step_m;
    motion.rotate_step_deg = options.rotate_step_deg;
    integrator_ = std::make_unique<o4a::ros1::TwistIntegrator>(motion);

    o4a::Pose2 start;
    if (pnh.hasParam("start_x")) {
      start = {pnh.param("start_x", 0.0), pnh.param("start_y", 0.0), pnh.param("start_theta", 0.0)};
    } else {
      o4a::sim::EpisodeSamplerOptions e;
      e.episodes_per_bin = 1;
      e.bins = {o4a::sim::PaperBins()[0]};
      start = o4a::sim::SampleEpisodes(*world_, e, pnh.param("seed", 0)).episodes.at(0).start;
    }
    sim_->Teleport(start);
    odom_frame_ = pnh.param<std::string>("odom_frame", "odom");
    base_frame_ = pnh.param<std::string>("base_frame", "base_link");
    front_frame_ = pnh.param<std::string>("front_frame", "camera_front");
    back_frame_ = pnh.param<std::string>("back_frame", "camera_back");
    laser_frame_ = pnh.param<std::string>("laser_frame", "laser");
    cmd_vel_timeout_ = o4a::ros1::PositiveParam(pnh, "cmd_vel_timeout", 0.5);

    front_pub_ = nh_.advertise<sensor_msgs::Image>("front/image_raw", 2);
    back_pub_ = nh_.advertise<sensor_msgs::Image>("back/image_raw", 2);
    scan_pub_ = nh_.advertise<sensor_msgs::LaserScan>("scan", 2);
    odom_pub_ = nh_.advertise<nav_msgs::Odometry>("odom", 10);
    cmd_sub_ = nh_.subscribe("cmd_vel", 10, &SimNode::OnCmdVel, this, ros::TransportHints().tcpNoDelay());
    teleport_sub_ = nh_.subscribe("teleport", 1, &SimNode::OnTeleport, this);
    PublishStaticFrames();
    OpenRecording(pnh.param<std::string>("record", ""));
    control_timer_ = nh_.createTimer(
        ros::Duration(1.0 / o4a::ros1::PositiveParam(pnh, "control_rate", 100.0)), &SimNode::OnControl, this);
    sensor_timer_ = nh_.createTimer(ros::Duration(1.0 / o4a::ros1::PositiveParam(pnh, "sensor_rate", 20.0)),
                                    &SimNode::OnSensors, this);
    ROS_INFO("o4a_sim_node: map %s, start (%.2f, %.2f, %.1f deg), %dx%d views", map.c_str(), start.x, start.y,
             o4a::RadToDeg(start.theta), options.camera.width, options.camera.height);
  }

  ~SimNode() {
#ifdef O4A_WITH_ROSBAG
    if (record_path_.empty()) return;
    bag_.close();
    std::filesystem::rename(record_path_ + ".active", record_path_);
    ROS_INFO("o4a_sim_node: recorded %s", record_path_.c_str());
#endif
  }

 private:
  void OpenRecording(const std::string& path) {
    if (path.empty()) return;
#ifdef O4A_WITH_ROSBAG
    bag_.open(path + ".active", rosbag::bagmode::Write);
    bag_.setCompression(rosbag::compression::LZ4);
    record_path_ = path;
#else
    throw o4a::InputError("~record", "",
                          "this build has no rosbag_storage (./run installs librosbag-storage-dev)");
#endif
  }

  template <typename Message>
  void Record(const std::string& topic, const ros::Time& t, const Message& m) {
#ifdef O4A_WITH_ROSBAG
    if (!record_path_.empty()) bag_.write(topic, t, m);
#endif
  }

  void OnCmdVel(const geometry_msgs::Twist& t) {
    twist_ = t;
    last_cmd_ = ros::Time::now();
    Record(cmd_sub_.getTopic(), last_cmd_, t);
  }

  void OnTeleport(const geometry_msgs::Pose2D& p) {
    sim_->Teleport({p.x, p.y, p.theta});
    integrator_->Feed(0.0, 0.0, 0.0, &steps_);  // motion under way is dropped, not taken from the new pose
    steps_.clear();
    ROS_INFO("o4a_sim_node: teleported to (%.2f, %.2f, %.1f deg)", p.x, p.y, o4a::RadToDeg(p.theta));
  }

  void OnControl(const ros::TimerEvent& e) {
    const ros::Time now = ros::Time::now();
    const bool live = !last_cmd_.isZero() && (now - last_cmd_).toSec() <= cmd_vel_timeout_;
    const double dt = last_control_.isZero() ? 0.0 : (now - last_control_).toSec();
    last_control_ = now;
    steps_.clear();
    integrator_->Feed(live ? twist_.linear.x : 0.0, live ? twist_.angular.z : 0.0, dt, &steps_);
    for (const o4a::Action a : steps_) {
      if (sim_->Step(a).collided) ROS_DEBUG("o4a_sim_node: FORWARD blocked by a wall");
    }
  }

  void OnSensors(const ros::TimerEvent&) {
    sim_->Observe(&obs_);
    std_msgs::Header h;
    h.stamp = ros::Time::now();
    h.frame_id = front_frame_;
    const sensor_msgs::Image front = o4a::ros1::ToRosImage(obs_.front, h);
    front_pub_.publish(front);
    h.frame_id = back_frame_;
    const sensor_msgs::Image back = o4a::ros1::ToRosImage(obs_.back, h);
    back_pub_.publish(back);
    h.frame_id = laser_frame_;
    const sensor_msgs::LaserScan scan = o4a::ros1::ToRosScan(obs_.scan, h);
    scan_pub_.publish(scan);
    Record(front_pub_.getTopic(), h.stamp, front);
    Record(back_pub_.getTopic(), h.stamp, back);
    Record(scan_pub_.getTopic(), h.stamp, scan);

    const o4a::Pose2 p = sim_->TruePose();
    nav_msgs::Odometry odom;
    odom.header.stamp = h.stamp;
    odom.header.frame_id = odom_frame_;
    odom.child_frame_id = base_frame_;
    odom.pose.pose.position.x = p.x;
    odom.pose.pose.position.y = p.y;
    odom.pose.pose.orientation = Yaw(p.theta);
    odom_pub_.publish(odom);
    Record(odom_pub_.getTopic(), h.stamp, odom);
    geometry_msgs::TransformStamped tf;
    tf.header = odom.header;
    tf.child_frame_id = base_frame_;
    tf.transform.translation.x = p.x;
    tf.transform.translation.y = p.y;
    tf.transform.rotation = odom.pose.pose.orientation;
    tf_.sendTransform(tf);
  }

  // The sensors sit at the robot's centre; the back camera faces backwards.
  void PublishStaticFrames() {
    std::vector<geometry_msgs::TransformStamped> frames;
    for (const auto& [frame, yaw] :
         {std::pair{front_frame_, 0.0}, {back_frame_, o4a::kPi}, {laser_frame_, 0.0}}) {
      geometry_msgs::TransformStamped t;
      t.header.stamp = ros::Time::now();
      t.header.frame_id = base_frame_;
      t.child_frame_id = frame;
      t.transform.rotation = Yaw(yaw);
      frames.push_back(t);
    }
    static_tf_.sendTransform(frames);
  }

  ros::NodeHandle nh_;
  std::unique_ptr<o4a::sim::World> world_;
  std::unique_ptr<o4a::sim::Simulator> sim_;
  std::unique_ptr<o4a::ros1::TwistIntegrator> integrator_;
  std::vector<o4a::Action> steps_;
  o4a::Observation obs_;
  geometry_msgs::Twist twist_;
  ros::Time last_cmd_, last_control_;
  double cmd_vel_timeout_ = 0.5;
  std::string odom_frame_, base_frame_, front_frame_, back_frame_, laser_frame_;
  ros::Publisher front_pub_, back_pub_, scan_pub_, odom_pub_;
  ros::Subscriber cmd_sub_, teleport_sub_;
  ros::Timer control_timer_, sensor_timer_;
  tf2_ros::TransformBroadcaster tf_;
  tf2_ros::StaticTransformBroadcaster static_tf_;
  std::string record_path_;
#ifdef O4A_WITH_ROSBAG
  rosbag::Bag bag_;
#endif
};

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "o4a_sim_node");
  try {
    SimNode node(ros::NodeHandle(), ros::NodeHandle("~"));
    ros::spin();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "o4a_sim_node: %s\n", e.what());  // before rosconsole may be up
    ROS_FATAL("o4a_sim_node: %s", e.what());
    return 2;
  }
  return 0;
}
