#pragma once
// A recording's continuous motion -> the paper's discrete actions, and the frames that go
// with them: the ROS-free half of `o4a import rosbag`.
//
// A recording is a timeline of velocity commands or odometry, and of camera frames. The
// robot's motion is cut into discrete steps (FORWARD 0.25 m, turns 15°), each with the time
// it completed; between two steps the robot is in one discrete state, and that state's
// frame is the camera frame nearest to the middle of the interval (away from the motion at
// either end). Time the robot stood still adds no step, so its frames are dropped.
#include <cstdint>
#include <vector>

#include "o4a/core/pose.h"
#include "o4a/ros/motion.h"

namespace o4a::ros1 {

struct TwistSample {
  double t = 0.0;  // seconds
  double linear = 0.0, angular = 0.0;
};

struct OdometrySample {
  double t = 0.0;
  Pose2 pose;
};

struct TimedStep {
  double t = 0.0;  // when the step completed
  Action action = Action::kForward;
};

// The steps a robot takes under these commands, integrated as o4a_sim_node does: each
// command holds until the next one or until `timeout_s` passes without one (then a stop),
// sampled every `tick_s`.
std::vector<TimedStep> StepsFromCommands(const std::vector<TwistSample>& commands,
                                         const MotionOptions& options, double timeout_s,
                                         double tick_s = 0.01);

// The steps odometry shows: the travelled distance along the heading and the unwrapped
// yaw, each rounded to whole steps; a step is taken when the rounded count grows (FORWARD)
// or changes (a turn). Backward motion has no action: it is undone before FORWARD counts.
std::vector<TimedStep> StepsFromOdometry(const std::vector<OdometrySample>& odometry,
                                         const MotionOptions& options);

// One trajectory of the imported dataset: frames[k] is the index of a camera frame and
// actions[k] the step from frame k to k + 1 (kNoAction for the last); states[k] is how many
// steps the robot had taken when frame k was seen.
struct DiscreteTrajectory {
  std::vector<std::int64_t> frames;
  std::vector<std::int8_t> actions;
  std::vector<std::int64_t> states;
};

// Pairs the steps with the camera frames (`frame_times`, ascending): the state before the
// first step, between each two steps, and after the last each take the frame nearest the
// middle of their interval, within [start, end] of the recording. A state no frame falls in
// (steps faster than the camera) ends the trajectory; the next begins at the next framed
// state. Trajectories of one frame are dropped.
std::vector<DiscreteTrajectory> PairStepsWithFrames(const std::vector<TimedStep>& steps,
                                                    const std::vector<double>& frame_times, double start,
                                                    double end);

}  // namespace o4a::ros1
