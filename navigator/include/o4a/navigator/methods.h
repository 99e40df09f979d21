#pragma once
// The methods `o4a navigate` evaluates — O4A, its ablations and the baselines of the paper's
// Table I — as one registry: their names, the graph they need at run time, their options from
// the config, and the thresholds calibration tunes for them.
#include <string>
#include <vector>

#include "o4a/navigator/baselines.h"
#include "o4a/navigator/calibration.h"
#include "o4a/navigator/navigator.h"

namespace o4a {
class Config;
}

namespace o4a::nav {

enum class Method {
  kO4a,
  kRandom,
  kSptm,
  kVing,
  kNoRepulsor,
  kNoAttractor,
  kOracle,
  kO4aGraph,    // O4A's potential with the attractor read off the graph (o4a's variant)
  kVingOracle,  // the paper's ViNG: the ground truth walks between its waypoints
};

enum class MethodFamily {
  kPotential,     // O4A's Algorithm 1 and its variants: stop threshold, repulsor radius and weight
  kGraphPlanner,  // SPTM / ViNG: stop, reach and waypoint thresholds
  kRandom,        // random walk with the oracle stop: nothing to tune
  kOracle,        // ground-truth shortest path: nothing to tune
};

struct MethodSpec {
  Method method;
  const char* name;  // as `--methods` and the reports spell it
  MethodFamily family;
  bool reads_graph;  // needs graph.h5 and the nodes' embeddings at run time
};

// Every method, one row each.
const std::vector<MethodSpec>& Methods();
const MethodSpec& Spec(Method method);
const char* MethodName(Method method);
// "o4a, random, …": every name, for messages.
std::string KnownMethods();
// InputError naming `option` for an unknown name.
Method ParseMethod(const std::string& name, const std::string& option);
// A comma-separated list ("o4a,ving"); InputError when a name is unknown or none is given.
std::vector<Method> ParseMethods(const std::string& comma_separated, const std::string& option);
bool ReadsGraph(const std::vector<Method>& methods);
bool Includes(const std::vector<Method>& methods, Method method);

// The config keys calibration tunes (for some method), which tuned.yaml may hold.
const std::vector<std::string>& TunedKeys();
// Every key tuned.yaml may hold ("o4a.nav.stop_threshold", …), as the reference that
// Config::Load checks a tuned file's keys against: a misspelled one is an InputError.
Config TunedSchema();
// `base` with the entries `tuned` (tuned.yaml: method → key → value) holds for `method`.
Config WithTuned(const Config& base, const Config& tuned, Method method);

// A potential method's navigator options: the config's, with the term its ablation leaves out
// off. Every method reads its collision box from here.
NavigatorOptions PotentialOptions(Method method, const Config& config);
// A graph planner's options (nav.graph_*); InputError on bad values.
GraphPolicyOptions GraphOptions(Method method, const Config& config);
// What calibration tunes for `method`, each starting at the config's value; empty for the
// methods with nothing to tune (random, oracle).
std::vector<TunedParameter> CalibrationParameters(Method method, const Config& config);

}  // namespace o4a::nav
