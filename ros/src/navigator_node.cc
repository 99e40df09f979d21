// o4a_navigator_node: the O4A navigator (o4a::nav::Navigator) behind a NavigateToImage
// action. Each decision takes a fresh synchronised front/back/scan triple, drives the chosen
// action as a timed twist on cmd_vel, stops, and waits for the views after the motion.
// Cancel/preempt stops the robot within one command period; sensors silent for longer than
// ~sensor_timeout stop it and end the goal as STALE_SENSORS.
//
// Parameters (private): ~bundle (required), ~environment (the bundle's p+ to use; default
// its first), ~dataset + the goal's dataset_frame, ~set (a list of "key=value" overriding the
// bundle's config, e.g. nav.stop_threshold=3), ~front_topic, ~back_topic, ~scan_topic, ~cmd_vel_topic,
// ~linear_speed (m/s), ~angular_speed (rad/s), ~command_rate (Hz), ~settle_time (s), ~sensor_timeout (s),
// ~sync_slop (s), ~max_steps, ~max_duration (s), ~end_on_blocked (end the goal as BLOCKED when the
// navigator reports its FORWARD blocked; default: go on, as `o4a navigate eval` does), ~latency_log (a CSV
// path: per decision, the milliseconds from the sensor callback to the cmd_vel publish and the navigator's
// part of them).
#include <actionlib/server/simple_action_server.h>
#include <geometry_msgs/Twist.h>
#include <message_filters/subscriber.h>
#include <message_filters/sync_policies/approximate_time.h>
#include <message_filters/synchronizer.h>
#include <o4a_ros/NavigateToImageAction.h>
#include <ros/ros.h>
#include <std_msgs/Bool.h>

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <fstream>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "o4a/core/config.h"
#include "o4a/core/dataset.h"
#include "o4a/core/errors.h"
#include "o4a/learn/bundle.h"
#include "o4a/learn/models.h"
#include "o4a/navigator/latent_model.h"
#include "o4a/navigator/navigator.h"
#include "o4a/ros/conversions.h"
#include "o4a/ros/decision_image.h"
#include "o4a/ros/motion.h"
#include "o4a/ros/params.h"
#include "o4a/ros/sensor_watchdog.h"
#include "o4a/sim/simulator.h"

namespace {

using o4a_ros::NavigateToImageAction;
using o4a_ros::NavigateToImageGoalConstPtr;
using o4a_ros::NavigateToImageResult;
using Clock = std::chrono::steady_clock;
namespace mf = message_filters;

double Ms(Clock::duration d) { return std::chrono::duration<double, std::milli>(d).count(); }

double Quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[static_cast<size_t>(q * (v.size() - 1) + 0.5)];
}

// The latest synchronised sensor triple.
struct Frame {
  sensor_msgs::ImageConstPtr front, back;
  sensor_msgs::LaserScanConstPtr scan;
  ros::Time stamp;
  Clock::time_point received;
};

class NavigatorNode {
 public:
  NavigatorNode(ros::NodeHandle nh, ros::NodeHandle pnh)
      : nh_(nh),
        server_(
            nh, "navigate_to_image", [this](const NavigateToImageGoalConstPtr& g) { Execute(g); }, false),
        watchdog_({pnh.param<std::string>("front_topic", "front/image_raw"),
                   pnh.param<std::string>("back_topic", "back/image_raw"),
                   pnh.param<std::string>("scan_topic", "scan")},
                  o4a::ros1::PositiveParam(pnh, "sensor_timeout", 1.0)) {
    const std::string bundle = pnh.param<std::string>("bundle", "");
    if (bundle.empty())
      throw o4a::InputError("~bundle", "", "the parameter is required (a model bundle folder)");
    const o4a::learn::BundleInfo info = o4a::learn::ReadBundleInfo(bundle);
    o4a::Config config = o4a::Config::FromString(info.config_yaml, bundle + "/bundle.yaml");
    for (const std::string& s : pnh.param<std::vector<std::string>>("set", {})) config.Set(s);
    std::string env = pnh.param<std::string>("environment", "");
    if (env.empty() && !info.geodesic_envs.empty()) env = info.geodesic_envs.front();
    const auto sim_options = o4a::sim::SimulatorOptions::FromConfig(config);
    width_ = sim_options.camera.width, height_ = sim_options.camera.height;
    motion_.forward_step_m = sim_options.forward_step_m;
    motion_.rotate_step_deg = sim_options.rotate_step_deg;
    std::shared_ptr<const o4a::learn::Models> models = o4a::learn::Models::Load(bundle);
    navigator_ = std::make_unique<o4a::nav::Navigator>(o4a::nav::MakeModelsLatent(models, env),
                                                       o4a::nav::NavigatorOptions::FromConfig(config));
    const std::string dataset = pnh.param<std::string>("dataset", "");
    if (!dataset.empty()) {
      dataset_.emplace(o4a::DatasetReader::Open(dataset));
      dataset_env_ = dataset_->FindEnvironment(env);
      if (dataset_env_ < 0)
        throw o4a::InputError(dataset, "envs/" + env, "the dataset has no such environment");
    }
    motion_.linear_speed = pnh.param("linear_speed", motion_.linear_speed);
    motion_.angular_speed = pnh.param("angular_speed", motion_.angular_speed);
    std::string why;
    if (!motion_.IsValid(&why)) throw o4a::InputError("~linear_speed/~angular_speed", "", why);
    command_period_ = 1.0 / o4a::ros1::PositiveParam(pnh, "command_rate", 50.0);
    settle_time_ = std::max(0.0, pnh.param("settle_time", 0.15));
    max_steps_ = pnh.param("max_steps", 500);
    end_on_blocked_ = pnh.param("end_on_blocked", false);
    max_duration_ = o4a::ros1::PositiveParam(pnh, "max_duration", 600.0);
    const std::string latency_log = pnh.param<std::string>("latency_log", "");
    if (!latency_log.empty()) {
      latency_log_.open(latency_log);
      if (!latency_log_) throw o4a::IoError(latency_log, "", "cannot write the latency log");
      latency_log_ << "step,total_ms,act_ms,overhead_ms\n";
    }

    cmd_pub_ = nh_.advertise<geometry_msgs::Twist>(pnh.param<std::string>("cmd_vel_topic", "cmd_vel"), 10);
    reached_pub_ = nh_.advertise<std_msgs::Bool>("reached", 1, true);
    image_pub_ = nh_.advertise<sensor_msgs::Image>("decision_image", 1);
    const ros::TransportHints hints = ros::TransportHints().tcpNoDelay();
    front_sub_.subscribe(nh_, pnh.param<std::string>("front_topic", "front/image_raw"), 2, hints);
    back_sub_.subscribe(nh_, pnh.param<std::string>("back_topic", "back/image_raw"), 2, hints);
    scan_sub_.subscribe(nh_, pnh.param<std::string>("scan_topic", "scan"), 2, hints);
    front_sub_.registerCallback(boost::function<void(const sensor_msgs::ImageConstPtr&)>(
        [this](const sensor_msgs::ImageConstPtr&) { Heard(0); }));
    back_sub_.registerCallback(boost::function<void(const sensor_msgs::ImageConstPtr&)>(
        [this](const sensor_msgs::ImageConstPtr&) { Heard(1); }));
    scan_sub_.registerCallback(boost::function<void(const sensor_msgs::LaserScanConstPtr&)>(
        [this](const sensor_msgs::LaserScanConstPtr&) { Heard(2); }));
    sync_ = std::make_unique<Sync>(Policy(10), front_sub_, back_sub_, scan_sub_);
    sync_->setMaxIntervalDuration(ros::Duration(o4a::ros1::PositiveParam(pnh, "sync_slop", 0.05)));
    sync_->registerCallback(&NavigatorNode::OnFrame, this);
    Publish(0.0, 0.0);
    server_.start();
    ROS_INFO("o4a_navigator_node: bundle %s, environment %s, %dx%d views", bundle.c_str(), env.c_str(),
             width_, height_);
  }

 private:
  using Policy =
      mf::sync_policies::ApproximateTime<sensor_msgs::Image, sensor_msgs::Image, sensor_msgs::LaserScan>;
  using Sync = mf::Synchronizer<Policy>;

  void Heard(int stream) {
    std::lock_guard<std::mutex> lock(mutex_);
    watchdog_.Heard(stream, ros::Time::now().toSec());
  }

  void OnFrame(const sensor_msgs::ImageConstPtr& f, const sensor_msgs::ImageConstPtr& b,
               const sensor_msgs::LaserScanConstPtr& s) {
    const Clock::time_point received = Clock::now();
    {
      std::lock_guard<std::mutex> lock(mutex_);
      frame_ = Frame{f, b, s, f->header.stamp, received};
    }
    frame_arrived_.notify_all();
  }

  void Publish(double linear, double angular) {
    geometry_msgs::Twist t;
    t.linear.x = linear;
    t.angular.z = angular;
    cmd_pub_.publish(t);
  }
  void Stop() { Publish(0.0, 0.0); }

  bool Fresh(std::string* why) {
    std::lock_guard<std::mutex> lock(mutex_);
    return watchdog_.AllFresh(ros::Time::now().toSec(), why);
  }

  // Ends the goal: stop first, then report.
  void Finish(uint8_t outcome, const std::string& message, int steps, double goal_distance) {
    Stop();
    NavigateToImageResult r;
    r.outcome = outcome;
    static const char* kNames[] = {"reached", "blocked", "timeout", "cancelled", "stale_sensors", "failed"};
    r.outcome_name = kNames[outcome];
    r.steps = steps;
    r.goal_distance = goal_distance;
    r.message = message;
    ROS_INFO("o4a_navigator_node: %s after %d steps: %s", r.outcome_name.c_str(), steps, message.c_str());
    if (outcome == NavigateToImageResult::REACHED)
      server_.setSucceeded(r, message);
    else if (outcome == NavigateToImageResult::CANCELLED)
      server_.setPreempted(r, message);
    else
      server_.setAborted(r, message);
  }

  bool GoalImages(const o4a_ros::NavigateToImageGoal& goal, o4a::Image* front, o4a::Image* back,
                  std::string* why) {
    if (goal.goal_front.data.empty() && goal.goal_back.data.empty()) {
      if (!dataset_) return (*why = "no goal images and no ~dataset for dataset_frame"), false;
      if (goal.dataset_frame < 0 || goal.dataset_frame >= dataset_->NumFrames(dataset_env_))
        return (*why = "dataset_frame " + std::to_string(goal.dataset_frame) + " out of range"), false;
      *front = dataset_->ReadImage(dataset_env_, goal.dataset_frame, false);
      *back = dataset_->ReadImage(dataset_env_, goal.dataset_frame, true);
      return true;
    }
    std::string w;
    if (!o4a::ros1::FromRosImage(goal.goal_front, width_, height_, front, &w))
      return (*why = "goal_front: " + w), false;
    if (!o4a::ros1::FromRosImage(goal.goal_back, width_, height_, back, &w))
      return (*why = "goal_back: " + w), false;
    return true;
  }

  // The first frame stamped at or after `not_before`; nullopt when the sensors went quiet or
  // the goal was cancelled meanwhile (`why` says which).
  std::optional<Frame> WaitForFrame(const ros::Time& not_before, bool* cancelled, std::string* why) {
    std::unique_lock<std::mutex> lock(mutex_);
    for (;;) {
      if (frame_ && frame_->stamp >= not_before) return frame_;
      if (server_.isPreemptRequested() || !ros::ok()) return (*cancelled = true), std::nullopt;
      const double now = ros::Time::now().toSec();
      if (!watchdog_.AllFresh(now, why)) return std::nullopt;
      if (now - not_before.toSec() > watchdog_.timeout_s())
        return (*why = "no synchronised front/back/scan triple within the timeout"), std::nullopt;
      // Woken by the frame itself (no polling delay); the timeout bounds a cancel's wait.
      frame_arrived_.wait_for(lock, std::chrono::milliseconds(10));
    }
  }

  // Drives one action; false when cancelled or the sensors went quiet (the robot stopped).
  bool Drive(o4a::Action action, bool* cancelled, std::string* why) {
    const o4a::ros1::TimedTwist t = o4a::ros1::ActionTwist(action, motion_);
    const ros::Time end = ros::Time::now() + ros::Duration(t.duration_s);
    ros::Rate rate(1.0 / command_period_);
    while (ros::Time::now() < end) {
      if (server_.isPreemptRequested() || !ros::ok()) return Stop(), (*cancelled = true), false;
      if (!Fresh(why)) return Stop(), false;
      Publish(t.linear, t.angular);
      rate.sleep();
    }
    Stop();
    return true;
  }

  void Execute(const NavigateToImageGoalConstPtr& goal) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      watchdog_.Arm(ros::Time::now().toSec());
    }
    std_msgs::Bool reached;
    reached_pub_.publish(reached);
    o4a::Image goal_front, goal_back;
    std::string why;
    if (!GoalImages(*goal, &goal_front, &goal_back, &why))
      return Finish(NavigateToImageResult::FAILED, why, 0, 0.0);
    navigator_->Reset(goal_front, goal_back);
    const int max_steps = goal->max_steps > 0 ? goal->max_steps : max_steps_;
    const double max_duration = goal->max_duration > 0 ? goal->max_duration : max_duration_;
    const ros::Time t0 = ros::Time::now();
    ros::Time not_before = t0;
    std::vector<double> total_ms, overhead_ms;
    int steps = 0;
    double d_h = 0.0;
    for (;;) {
      if (steps >= max_steps || (ros::Time::now() - t0).toSec() > max_duration)
        return Finish(NavigateToImageResult::TIMEOUT, "no STOP within the step or time limit", steps, d_h);
      bool cancelled = false;
      const std::optional<Frame> frame = WaitForFrame(not_before, &cancelled, &why);
      if (cancelled) return Finish(NavigateToImageResult::CANCELLED, "cancelled", steps, d_h);
      if (!frame) return Finish(NavigateToImageResult::STALE_SENSORS, why, steps, d_h);
      o4a::Image front, back;
      if (!o4a::ros1::FromRosImage(*frame->front, width_, height_, &front, &why) ||
          !o4a::ros1::FromRosImage(*frame->back, width_, height_, &back, &why))
        return Finish(NavigateToImageResult::FAILED, why, steps, d_h);
      const auto act0 = Clock::now();
      o4a::nav::Decision d;
      try {
        d = navigator_->Act(front, back, o4a::ros1::FromRosScan(*frame->scan));
      } catch (const o4a::nav::NumericalError& e) {
        return Finish(NavigateToImageResult::FAILED, e.what(), steps, d_h);
      }
      const auto act1 = Clock::now();
      d_h = d.goal_distance;
      const bool going_on = d.status == o4a::nav::NavStatus::kRunning ||
                            (d.status == o4a::nav::NavStatus::kBlocked && !end_on_blocked_);
      const bool moving = going_on && d.action != o4a::Action::kStop;
      if (moving)
        Publish(o4a::ros1::ActionTwist(d.action, motion_).linear,
                o4a::ros1::ActionTwist(d.action, motion_).angular);
      const auto published = Clock::now();
      total_ms.push_back(Ms(published - frame->received));
      overhead_ms.push_back(Ms(published - frame->received) - Ms(act1 - act0));
      if (latency_log_.is_open())
        latency_log_ << steps << ',' << total_ms.back() << ',' << Ms(act1 - act0) << ',' << overhead_ms.back()
                     << std::endl;
      server_.publishFeedback(o4a::ros1::ToFeedback(d, steps));
      if (image_pub_.getNumSubscribers() > 0) {
        std_msgs::Header h;
        h.stamp = frame->stamp;
        image_pub_.publish(
            o4a::ros1::ToRosImage(o4a::ros1::RenderDecision(front, back, goal_front, goal_back, d), h));
      }
      const std::string latency = "decision latency (sensor callback to cmd_vel) median " +
                                  std::to_string(Quantile(total_ms, 0.5)) + " ms, p99 " +
                                  std::to_string(Quantile(total_ms, 0.99)) + " ms; ROS overhead median " +
                                  std::to_string(Quantile(overhead_ms, 0.5)) + " ms";
      if (d.status == o4a::nav::NavStatus::kReached) {
        reached.data = true;
        reached_pub_.publish(reached);
        return Finish(NavigateToImageResult::REACHED, d.why + "; " + latency, steps, d_h);
      }
      // The navigator reports a FORWARD blocked for a while and goes on rotating, as `o4a navigate
      // eval` lets it; ~end_on_blocked makes that the goal's end instead.
      if (d.status == o4a::nav::NavStatus::kBlocked && end_on_blocked_)
        return Finish(NavigateToImageResult::BLOCKED, d.why + "; " + latency, steps, d_h);
      if (!moving)
        return Finish(NavigateToImageResult::FAILED, "the navigator neither moved nor stopped", steps, d_h);
      if (!Drive(d.action, &cancelled, &why))
        return Finish(cancelled ? NavigateToImageResult::CANCELLED : NavigateToImageResult::STALE_SENSORS,
                      cancelled ? "cancelled" : why, steps + 1, d_h);
      ++steps;
      not_before = ros::Time::now() + ros::Duration(settle_time_);
    }
  }

  ros::NodeHandle nh_;
  actionlib::SimpleActionServer<NavigateToImageAction> server_;
  std::mutex mutex_;  // frame_, watchdog_
  std::condition_variable frame_arrived_;
  o4a::ros1::SensorWatchdog watchdog_;
  std::optional<Frame> frame_;
  std::unique_ptr<o4a::nav::Navigator> navigator_;
  std::optional<o4a::DatasetReader> dataset_;
  int dataset_env_ = -1;
  int width_ = 0, height_ = 0;
  o4a::ros1::MotionOptions motion_;
  double command_period_ = 0.02, settle_time_ = 0.15, max_duration_ = 600.0;
  int max_steps_ = 500;
  bool end_on_blocked_ = false;
  std::ofstream latency_log_;
  ros::Publisher cmd_pub_, reached_pub_, image_pub_;
  mf::Subscriber<sensor_msgs::Image> front_sub_, back_sub_;
  mf::Subscriber<sensor_msgs::LaserScan> scan_sub_;
  std::unique_ptr<Sync> sync_;
};

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "o4a_navigator_node");
  try {
    ros::AsyncSpinner spinner(2);  // sensor callbacks keep coming while a goal executes
    NavigatorNode node(ros::NodeHandle(), ros::NodeHandle("~"));
    spinner.start();
    ros::waitForShutdown();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "o4a_navigator_node: %s\n", e.what());  // before rosconsole may be up
    ROS_FATAL("o4a_navigator_node: %s", e.what());
    return 2;
  }
  return 0;
}
