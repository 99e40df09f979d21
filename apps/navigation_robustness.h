#pragma once
// How a bundle navigates in a world that changed after it learned (issue "a world that is not
// perfect"): one `navigate eval` per condition — noisier or calmer wheels, moved furniture,
// another time of day, cameras — with configs/realistic.yaml's levels, and the table and
// picture of SR per bin against the condition. Shared by `o4a navigate robustness`, `o4a demo`
// and bench/robustness.sh.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "o4a/core/observation.h"
#include "stages.h"

namespace o4a::app {

struct RobustnessCondition {
  std::string name;              // as --conditions names it: exact, actuation0.5, changes3, light, …
  std::string label;             // for tables and the figure
  std::vector<std::string> set;  // config keys it adds (key=value) on top of the bundle's own
  int changes = 0;               // obstacles moved after the collection (navigate eval --changes)
};

// exact (the world as collected), actuation0.5 / 1 / 2 (the LoCoBot noise at that scale, sliding
// along walls), changes3 / 6, light, cameras: the default list.
const std::vector<std::string>& RobustnessConditionNames();
// A condition by name; also actuationS and changesK for any S ≥ 0, K ≥ 1. InputError otherwise.
RobustnessCondition RobustnessConditionNamed(const std::string& name);

struct RobustnessRow {
  RobustnessCondition condition;
  viz::NavigationReport report;
};

// One evaluation of `base` per condition into base.out/NAME (a condition whose report reads back
// is kept: resumable), then base.out/robustness.json, .md and .png (SR per bin of the first method).
std::vector<RobustnessRow> RunRobustness(const NavigateRequest& base,
                                         const std::vector<std::string>& conditions);

nlohmann::json RobustnessJson(const NavigateRequest& base, const std::vector<RobustnessRow>& rows);
std::string RobustnessMarkdown(const std::vector<RobustnessRow>& rows);
Image RobustnessFigure(const std::vector<RobustnessRow>& rows, const std::string& method);

}  // namespace o4a::app
