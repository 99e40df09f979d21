#pragma once
// Which sensor streams have gone quiet: the navigator node stops the robot and reports the
// streams named here rather than decide on old data. Times are seconds on one clock (ROS
// time in the node, plain numbers in tests).
#include <string>
#include <vector>

namespace o4a::ros1 {

class SensorWatchdog {
 public:
  // `streams`: the names reported (e.g. the topics); `timeout_s`: the longest allowed gap.
  SensorWatchdog(std::vector<std::string> streams, double timeout_s);
  // Stream `index` delivered a message received at `time_s`.
  void Heard(int index, double time_s);
  // Start counting from `time_s` for streams never heard (a node just started, a new goal).
  void Arm(double time_s);
  // True when every stream was heard within the timeout of `now_s`; otherwise `why` lists
  // the silent ones and how long each has been silent.
  bool AllFresh(double now_s, std::string* why) const;
  double timeout_s() const { return timeout_s_; }

 private:
  std::vector<std::string> streams_;
  std::vector<double> last_;  // -inf until heard
  double armed_;
  double timeout_s_;
};

}  // namespace o4a::ros1
