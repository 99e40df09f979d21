#pragma once
// Import of the authors' Python data layout (montrealrobotics/one4all) into an o4a
// dataset, so Habitat-collected data can be audited:
//   DIR/[<env>/]traj_<k>/images/<t>.png   front|back side by side (one image)
//   DIR/[<env>/]traj_<k>/meta/<t>.json    {"pose": {"x", "y", "z", "orientation.w|x|y|z"},
//                                          "actions": {...: Habitat id 0 STOP 1 FORWARD 2 LEFT 3 RIGHT}}
#include <cstdint>
#include <string>

#include "o4a/core/progress.h"

namespace o4a {

struct ImportSummary {
  int environments = 0;
  int trajectories = 0;
  std::int64_t frames = 0;
  std::string BriefReport() const;
};

ImportSummary ImportOne4AllDirectory(const std::string& dir, const std::string& out_path,
                                     const ProgressCallback& progress);

}  // namespace o4a
