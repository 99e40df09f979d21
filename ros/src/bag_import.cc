#include "o4a/ros/bag_import.h"

#include <geometry_msgs/Twist.h>
#include <geometry_msgs/TwistStamped.h>
#include <nav_msgs/Odometry.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/Image.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <set>
#include <sstream>

#include "o4a/core/errors.h"
#include "o4a/ros/conversions.h"
#include "o4a/ros/motion_discretisation.h"

namespace o4a::ros1 {

std::string BagImportSummary::BriefReport() const {
  std::ostringstream s;
  s << counts.trajectories << " trajectories, " << counts.frames << " frames (of " << camera_frames
    << " camera frames; " << steps << " steps from " << motion_source;
  if (splits > 0) s << ", " << splits << " cuts where steps outran the camera";
  s << ")";
  return s.str();
}

namespace {

// What the first pass keeps: times (the bag's receive times, one clock for every topic) and
// the motion; images are decoded in the second pass, only for the frames kept.
struct BagTimeline {
  std::vector<double> front_times, back_times;
  std::vector<TwistSample> commands;
  std::vector<OdometrySample> odometry;
  double start = 0.0, end = 0.0;
};

double Yaw(const geometry_msgs::Quaternion& q) {
  return std::atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z));
}

// Every requested topic must be in the bag with the type it is read as.
void CheckTopics(const rosbag::Bag& bag, const std::string& path,
                 const std::vector<std::pair<std::string, std::vector<std::string>>>& wanted) {
  rosbag::View all(bag);
  std::map<std::string, std::string> types;
  for (const rosbag::ConnectionInfo* c : all.getConnections()) types[c->topic] = c->datatype;
  if (types.empty() || all.size() == 0) throw InputError(path, "", "the bag holds no messages");
  for (const auto& [topic, accepted] : wanted) {
    const auto it = types.find(topic);
    if (it == types.end()) {
      std::string listed;
      for (const auto& [t, type] : types) listed += (listed.empty() ? "" : ", ") + t + " (" + type + ")";
      throw InputError(path, topic, "no such topic in the bag; it has: " + listed);
    }
    if (std::find(accepted.begin(), accepted.end(), it->second) == accepted.end())
      throw InputError(path, topic, "has type " + it->second + ", expected " + accepted.front());
  }
}

BagTimeline ReadTimeline(const rosbag::Bag& bag, const std::string& path, const BagImportOptions& o) {
  std::vector<std::string> topics = {o.front_topic, o.back_topic};
  if (!o.cmd_vel_topic.empty()) topics.push_back(o.cmd_vel_topic);
  if (!o.odom_topic.empty()) topics.push_back(o.odom_topic);
  rosbag::View view(bag, rosbag::TopicQuery(topics));
  BagTimeline tl;
  tl.start = view.getBeginTime().toSec();
  tl.end = view.getEndTime().toSec();
  for (const rosbag::MessageInstance& m : view) {
    const double t = m.getTime().toSec();
    const std::string& topic = m.getTopic();
    if (topic == o.front_topic) tl.front_times.push_back(t);
    if (topic == o.back_topic) tl.back_times.push_back(t);
    if (topic == o.cmd_vel_topic) {
      geometry_msgs::Twist twist;
      if (const auto stamped = m.instantiate<geometry_msgs::TwistStamped>())
        twist = stamped->twist;
      else if (const auto plain = m.instantiate<geometry_msgs::Twist>())
        twist = *plain;
      if (!std::isfinite(twist.linear.x) || !std::isfinite(twist.angular.z))
        throw InputError(path, topic, "non-finite velocity at t = " + std::to_string(t));
      tl.commands.push_back({t, twist.linear.x, twist.angular.z});
    }
    if (topic == o.odom_topic) {
      const auto odom = m.instantiate<nav_msgs::Odometry>();
      const auto& p = odom->pose.pose;
      const Pose2 pose{p.position.x, p.position.y, Yaw(p.orientation)};
      if (!std::isfinite(pose.x) || !std::isfinite(pose.y) || !std::isfinite(pose.theta))
        throw InputError(path, topic, "non-finite pose at t = " + std::to_string(t));
      tl.odometry.push_back({t, pose});
    }
  }
  if (tl.front_times.empty()) throw InputError(path, o.front_topic, "no images");
  if (tl.back_times.empty()) throw InputError(path, o.back_topic, "no images");
  return tl;
}

// Front frames with a back frame within the tolerance: (front index, back index, time).
struct ViewPair {
  std::int64_t front = 0, back = 0;
  double t = 0.0;
};

std::vector<ViewPair> PairViews(const BagTimeline& tl, double tolerance) {
  std::vector<ViewPair> pairs;
  size_t j = 0;
  for (size_t i = 0; i < tl.front_times.size(); ++i) {
    const double t = tl.front_times[i];
    while (j + 1 < tl.back_times.size() &&
           std::abs(tl.back_times[j + 1] - t) <= std::abs(tl.back_times[j] - t))
      ++j;
    if (std::abs(tl.back_times[j] - t) <= tolerance)
      pairs.push_back({static_cast<std::int64_t>(i), static_cast<std::int64_t>(j), t});
  }
  return pairs;
}

Pose2 NearestOdometry(const std::vector<OdometrySample>& odometry, double t) {
  const auto it = std::lower_bound(odometry.begin(), odometry.end(), t,
                                   [](const OdometrySample& s, double x) { return s.t < x; });
  if (it == odometry.begin()) return it->pose;
  if (it == odometry.end()) return odometry.back().pose;
  return (it->t - t < t - std::prev(it)->t) ? it->pose : std::prev(it)->pose;
}

// The pose after each step, by dead reckoning from the origin.
std::vector<Pose2> DeadReckoning(const std::vector<TimedStep>& steps, const EnvironmentInfo& info) {
  std::vector<Pose2> poses{{0.0, 0.0, 0.0}};
  for (const TimedStep& s : steps) {
    Pose2 p = poses.back();
    if (s.action == Action::kForward) {
      p.x += info.forward_step_m * std::cos(p.theta);
      p.y += info.forward_step_m * std::sin(p.theta);
    } else if (s.action == Action::kRotateLeft) {
      p.theta = WrapAngle(p.theta + DegToRad(info.rotate_step_deg));
    } else if (s.action == Action::kRotateRight) {
      p.theta = WrapAngle(p.theta - DegToRad(info.rotate_step_deg));
    }
    poses.push_back(p);
  }
  return poses;
}

// Decodes the kept frames of one camera topic: message index -> image.
std::map<std::int64_t, Image> ReadImages(const rosbag::Bag& bag, const std::string& path,
                                         const std::string& topic, const std::set<std::int64_t>& wanted,
                                         const EnvironmentInfo& info) {
  std::map<std::int64_t, Image> images;
  rosbag::View view(bag, rosbag::TopicQuery(topic));
  std::int64_t index = 0;
  for (const rosbag::MessageInstance& m : view) {
    if (wanted.count(index)) {
      const auto msg = m.instantiate<sensor_msgs::Image>();
      Image image;
      std::string why;
      if (!msg || !FromRosImage(*msg, info.image_width, info.image_height, &image, &why))
        throw InputError(path, topic, "image " + std::to_string(index) + ": " + (msg ? why : "not an Image"));
      images.emplace(index, std::move(image));
    }
    ++index;
  }
  return images;
}

// One bag: its trajectories appended to `writer`, its counts added to `summary`.
void ImportBag(const BagImportOptions& o, const std::string& path, const MotionOptions& motion,
               const EnvironmentInfo& info, DatasetWriter* writer, BagImportSummary* summary) {
  rosbag::Bag bag;
  bag.open(path, rosbag::bagmode::Read);
  std::vector<std::pair<std::string, std::vector<std::string>>> wanted = {
      {o.front_topic, {"sensor_msgs/Image"}}, {o.back_topic, {"sensor_msgs/Image"}}};
  if (!o.cmd_vel_topic.empty())
    wanted.push_back({o.cmd_vel_topic, {"geometry_msgs/Twist", "geometry_msgs/TwistStamped"}});
  if (!o.odom_topic.empty()) wanted.push_back({o.odom_topic, {"nav_msgs/Odometry"}});
  CheckTopics(bag, path, wanted);

  const BagTimeline tl = ReadTimeline(bag, path, o);
  const std::vector<TimedStep> steps = o.odom_topic.empty()
                                           ? StepsFromCommands(tl.commands, motion, o.cmd_vel_timeout_s)
                                           : StepsFromOdometry(tl.odometry, motion);
  if (steps.empty()) throw InputError(path, "", "the robot never moved a whole step (nothing to import)");
  const std::vector<ViewPair> views = PairViews(tl, o.pair_tolerance_s);
  if (views.empty())
    throw InputError(path, o.back_topic,
                     "no back frame within " + std::to_string(o.pair_tolerance_s) + " s of a front frame");
  std::vector<double> view_times;
  for (const ViewPair& v : views) view_times.push_back(v.t);
  const auto trajectories = PairStepsWithFrames(steps, view_times, tl.start, tl.end);

  std::set<std::int64_t> fronts, backs;
  for (const auto& t : trajectories)
    for (const std::int64_t f : t.frames) fronts.insert(views[f].front), backs.insert(views[f].back);
  const auto front_images = ReadImages(bag, path, o.front_topic, fronts, info);
  const auto back_images = ReadImages(bag, path, o.back_topic, backs, info);
  const std::vector<Pose2> reckoned = DeadReckoning(steps, info);
  for (const auto& t : trajectories) {
    TrajectoryRecord rec;
    for (size_t k = 0; k < t.frames.size(); ++k) {
      const ViewPair& v = views[t.frames[k]];
      rec.front.push_back(front_images.at(v.front));
      rec.back.push_back(back_images.at(v.back));
      rec.actions.push_back(t.actions[k]);
      rec.poses.push_back(o.odom_topic.empty() ? reckoned[t.states[k]] : NearestOdometry(tl.odometry, v.t));
    }
    writer->Append(rec);
    summary->counts.trajectories += 1;
    summary->counts.frames += static_cast<std::int64_t>(t.frames.size());
  }
  summary->splits += trajectories.empty() ? 0 : static_cast<std::int64_t>(trajectories.size()) - 1;
  summary->steps += static_cast<std::int64_t>(steps.size());
  summary->camera_frames += static_cast<std::int64_t>(tl.front_times.size());
}

}  // namespace

BagImportSummary ImportRosbags(const BagImportOptions& o, const std::string& out_path,
                               const std::string& config_yaml, const ProgressCallback& progress) {
  if (o.bags.empty()) throw InputError("import rosbag", "BAG", "no bag given");
  if (o.front_topic.empty() || o.back_topic.empty())
    throw InputError("import rosbag", "--front/--back", "both camera topics are required");
  if (o.cmd_vel_topic.empty() && o.odom_topic.empty())
    throw InputError("import rosbag", "--cmd-vel/--odom",
                     "give the motion: a cmd_vel topic, odometry, or both");
  if (o.environment.empty() || !std::all_of(o.environment.begin(), o.environment.end(),
                                            [](unsigned char c) { return std::isalnum(c) || c == '_'; }))
    throw InputError("import rosbag", "--env", "'" + o.environment + "' must be letters, digits and _");
  if (o.info.image_width <= 0 || o.info.image_height <= 0)
    throw InputError("import rosbag", "image size", "must be > 0");
  MotionOptions motion;
  motion.forward_step_m = o.info.forward_step_m;
  motion.rotate_step_deg = o.info.rotate_step_deg;
  std::string why;
  if (!motion.IsValid(&why)) throw InputError("import rosbag", "step sizes", why);

  BagImportSummary summary;
  summary.motion_source = o.odom_topic.empty() ? "cmd_vel" : "odometry";
  EnvironmentInfo info = o.info;
  info.name = o.environment;
  info.map_spec =
      "rosbag:" + o.bags.front() + (o.odom_topic.empty() ? " (poses: dead reckoning, not measured)" : "");
  DatasetWriter writer(out_path, config_yaml);
  writer.BeginEnvironment(info);
  for (size_t b = 0; b < o.bags.size(); ++b) {
    try {
      ImportBag(o, o.bags[b], motion, info, &writer, &summary);
    } catch (const rosbag::BagException& e) {
      throw InputError(o.bags[b], "", std::string("cannot read the bag: ") + e.what());
    }
    if (progress && !progress(static_cast<std::int64_t>(b + 1), static_cast<std::int64_t>(o.bags.size()), ""))
      throw InputError("import rosbag", "", "cancelled");
  }
  if (summary.counts.frames == 0) throw InputError(o.bags.front(), "", "no trajectory of two or more frames");
  writer.EndEnvironment();
  writer.Finish();
  summary.counts.environments = 1;
  return summary;
}

}  // namespace o4a::ros1
