#pragma once
// ROS messages <-> o4a's types (images, scans, the navigator's decisions). Needs the
// message headers only, no master, so the unit tests run without ROS running.
#include <o4a_ros/NavigateToImageFeedback.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/LaserScan.h>
#include <std_msgs/Header.h>

#include <cstddef>  // before observation.h, which uses size_t without it
#include <string>

#include "o4a/core/observation.h"
#include "o4a/navigator/policy.h"

namespace o4a::ros1 {

// An image in rgb8, bgr8, rgba8, bgra8 or mono8 as o4a's RGB, resized (area averaging) to
// width × height when both are > 0 and differ from the message's. False with `why` for an
// unknown encoding or a buffer shorter than height × step.
bool FromRosImage(const sensor_msgs::Image& msg, int width, int height, Image* out, std::string* why);
sensor_msgs::Image ToRosImage(const Image& image, const std_msgs::Header& header);

// A scan in o4a's convention: NaN, ±inf and readings outside [range_min, range_max] (REP 117:
// invalid) become range_max, "no return".
LaserScan FromRosScan(const sensor_msgs::LaserScan& msg);
sensor_msgs::LaserScan ToRosScan(const LaserScan& scan, const std_msgs::Header& header);

// The action's feedback for one decision after `steps` steps.
o4a_ros::NavigateToImageFeedback ToFeedback(const nav::Decision& decision, int steps);

}  // namespace o4a::ros1
