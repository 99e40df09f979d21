#include "o4a/ros/sensor_watchdog.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdio>
#include <limits>

namespace o4a::ros1 {

SensorWatchdog::SensorWatchdog(std::vector<std::string> streams, double timeout_s)
    : streams_(std::move(streams)),
      last_(streams_.size(), -std::numeric_limits<double>::infinity()),
      armed_(-std::numeric_limits<double>::infinity()),
      timeout_s_(timeout_s) {
  assert(timeout_s > 0);
}

void SensorWatchdog::Heard(int index, double time_s) {
  assert(index >= 0 && index < static_cast<int>(last_.size()));
  last_[index] = std::max(last_[index], time_s);
}

void SensorWatchdog::Arm(double time_s) { armed_ = time_s; }

bool SensorWatchdog::AllFresh(double now_s, std::string* why) const {
  std::string silent;
  for (size_t i = 0; i < streams_.size(); ++i) {
    if (now_s - last_[i] <= timeout_s_) continue;
    // Never heard: a stream gets the timeout from Arm before it counts as missing.
    if (std::isinf(last_[i]) && now_s - armed_ <= timeout_s_) continue;
    char buf[96];
    if (std::isinf(last_[i]))
      std::snprintf(buf, sizeof(buf), "never received");
    else
      std::snprintf(buf, sizeof(buf), "silent for %.2f s", now_s - last_[i]);
    silent += (silent.empty() ? "" : ", ") + streams_[i] + " " + buf;
  }
  if (why) {
    char timeout[48];
    std::snprintf(timeout, sizeof(timeout), " (timeout %.2f s)", timeout_s_);
    *why = silent.empty() ? "" : silent + timeout;
  }
  return silent.empty();
}

}  // namespace o4a::ros1
