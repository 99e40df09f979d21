#pragma once
// Checked reads of a node's private parameters: a bad value is an InputError naming it.
#include <ros/node_handle.h>

#include <string>

#include "o4a/core/errors.h"

namespace o4a::ros1 {

inline double PositiveParam(const ::ros::NodeHandle& private_nh, const std::string& name, double fallback) {
  const double v = private_nh.param(name, fallback);
  if (!(v > 0)) throw InputError("~" + name, "", "must be > 0, got " + std::to_string(v));
  return v;
}

}  // namespace o4a::ros1
