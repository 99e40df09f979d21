// o4a_send_goal: sends one NavigateToImage goal (a dataset frame of the navigator's
// ~dataset), prints each decision's feedback and the result, and the robot's pose from
// `odom` when the goal ends and a second later. Exit code: 0 reached, 1 any other outcome, 2 no server.
//
// usage: o4a_send_goal --frame N [--timeout S] [--cancel-after S] [--max-steps N]
#include <actionlib/client/simple_action_client.h>
#include <nav_msgs/Odometry.h>
#include <o4a_ros/NavigateToImageAction.h>
#include <ros/ros.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <mutex>
#include <string>

#include "o4a/core/pose.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "o4a_send_goal", ros::init_options::AnonymousName);
  long frame = -1;
  double timeout = 120.0, cancel_after = -1.0;
  int max_steps = 0;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string k = argv[i];
    if (k == "--frame")
      frame = std::stol(argv[i + 1]);
    else if (k == "--timeout")
      timeout = std::stod(argv[i + 1]);
    else if (k == "--cancel-after")
      cancel_after = std::stod(argv[i + 1]);
    else if (k == "--max-steps")
      max_steps = std::stoi(argv[i + 1]);
    else {
      std::fprintf(stderr, "o4a_send_goal: unknown option %s\n", k.c_str());
      return 2;
    }
  }
  if (frame < 0) {
    std::fprintf(stderr, "usage: %s --frame N [--timeout S] [--cancel-after S] [--max-steps N]\n", argv[0]);
    return 2;
  }
  ros::NodeHandle nh;
  std::mutex mutex;
  nav_msgs::Odometry odom;
  bool have_odom = false;
  ros::Subscriber sub =
      nh.subscribe<nav_msgs::Odometry>("odom", 10, [&](const nav_msgs::OdometryConstPtr& m) {
        std::lock_guard<std::mutex> lock(mutex);
        odom = *m;
        have_odom = true;
      });
  ros::AsyncSpinner spinner(1);
  spinner.start();
  actionlib::SimpleActionClient<o4a_ros::NavigateToImageAction> client("navigate_to_image", false);
  if (!client.waitForServer(ros::Duration(30.0))) {
    std::fprintf(stderr, "o4a_send_goal: no navigate_to_image server within 30 s\n");
    return 2;
  }
  o4a_ros::NavigateToImageGoal goal;
  goal.dataset_frame = frame;
  goal.max_steps = max_steps;
  client.sendGoal(goal, {}, {}, [](const o4a_ros::NavigateToImageFeedbackConstPtr& f) {
    std::printf("step %d action %s d_h %.3f\n", f->steps, f->action_name.c_str(), f->goal_distance);
    std::fflush(stdout);
  });
  bool done = false;
  if (cancel_after >= 0) {
    done = client.waitForResult(ros::Duration(cancel_after));
    if (!done) {
      client.cancelGoal();
      std::printf("cancel sent\n");
      done = client.waitForResult(ros::Duration(5.0));
    }
  } else {
    done = client.waitForResult(ros::Duration(timeout));
  }
  if (!done) {
    client.cancelGoal();
    std::printf("result none (no result within the timeout)\n");
    return 1;
  }
  const auto result = client.getResult();
  std::printf("result %s steps %d d_h %.3f: %s\n", result->outcome_name.c_str(), result->steps,
              result->goal_distance, result->message.c_str());
  // The pose just after the goal ended, and again a second later: a stopped robot stays put.
  for (const char* label : {"pose", "pose_later"}) {
    ros::Duration(label[4] ? 1.0 : 0.2).sleep();
    std::lock_guard<std::mutex> lock(mutex);
    if (!have_odom) break;
    const auto& q = odom.pose.pose.orientation;
    std::printf("%s %.4f %.4f %.4f\n", label, odom.pose.pose.position.x, odom.pose.pose.position.y,
                2 * std::atan2(q.z, q.w));
  }
  return result->outcome == o4a_ros::NavigateToImageResult::REACHED ? 0 : 1;
}
