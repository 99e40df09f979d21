#include "o4a/navigator/methods.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "o4a/core/config.h"
#include "o4a/core/errors.h"

namespace o4a::nav {

const std::vector<MethodSpec>& Methods() {
  static const std::vector<MethodSpec> kMethods = {
      {Method::kO4a, "o4a", MethodFamily::kPotential, false},
      {Method::kRandom, "random", MethodFamily::kRandom, false},
      {Method::kSptm, "sptm", MethodFamily::kGraphPlanner, true},
      {Method::kVing, "ving", MethodFamily::kGraphPlanner, true},
      {Method::kNoRepulsor, "no_repulsor", MethodFamily::kPotential, false},
      {Method::kNoAttractor, "no_attractor", MethodFamily::kPotential, false},
      {Method::kOracle, "oracle", MethodFamily::kOracle, false},
      {Method::kO4aGraph, "o4a_graph", MethodFamily::kPotential, true},
      {Method::kVingOracle, "ving_oracle", MethodFamily::kGraphPlanner, true},
  };
  return kMethods;
}

const MethodSpec& Spec(Method method) {
  for (const auto& m : Methods())
    if (m.method == method) return m;
  O4A_CHECK(false, "a method without a registry row");
  return Methods().front();
}

const char* MethodName(Method method) { return Spec(method).name; }

std::string KnownMethods() {
  std::string out;
  for (const auto& m : Methods()) out += (out.empty() ? "" : ", ") + std::string(m.name);
  return out;
}

Method ParseMethod(const std::string& name, const std::string& option) {
  for (const auto& m : Methods())
    if (name == m.name) return m.method;
  throw InputError(option, name, "unknown method (known: " + KnownMethods() + ")");
}

std::vector<Method> ParseMethods(const std::string& text, const std::string& option) {
  std::vector<Method> out;
  std::stringstream s(text);
  std::string m;
  while (std::getline(s, m, ','))
    if (!m.empty()) out.push_back(ParseMethod(m, option));
  if (out.empty()) throw InputError(option, "", "no method given");
  return out;
}

bool ReadsGraph(const std::vector<Method>& methods) {
  return std::any_of(methods.begin(), methods.end(), [](Method m) { return Spec(m).reads_graph; });
}

bool Includes(const std::vector<Method>& methods, Method method) {
  return std::find(methods.begin(), methods.end(), method) != methods.end();
}

const std::vector<std::string>& TunedKeys() {
  static const std::vector<std::string> kKeys = {"nav.stop_threshold",          "nav.repulsor_radius",
                                                 "nav.repulsor_weight",         "nav.graph_stop_probability",
                                                 "nav.graph_reach_probability", "nav.graph_waypoint_hops"};
  return kKeys;
}

Config TunedSchema() {
  Config schema;
  for (const MethodSpec& spec : Methods())
    for (const std::string& key : TunedKeys()) schema.Override(std::string(spec.name) + "." + key, "0");
  return Config::FromString(schema.ToYaml(), "of tuned values (o4a navigate calibrate)");
}

Config WithTuned(const Config& base, const Config& tuned, Method method) {
  Config c = base;
  for (const std::string& key : TunedKeys()) {
    const std::string full = std::string(MethodName(method)) + "." + key;
    if (tuned.Has(full)) c.Override(key, std::to_string(tuned.GetDouble(full, 0.0)));
  }
  return c;
}

NavigatorOptions PotentialOptions(Method method, const Config& config) {
  NavigatorOptions o = NavigatorOptions::FromConfig(config);
  if (method == Method::kNoRepulsor) o.repulsor = false;
  if (method == Method::kNoAttractor) o.attractor = false;
  return o;
}

GraphPolicyOptions GraphOptions(Method method, const Config& c) {
  GraphPolicyOptions o;
  o.weighted = method != Method::kSptm;
  o.oracle_controller = method == Method::kVingOracle;
  o.waypoint_hops = static_cast<int>(std::lround(c.GetDouble("nav.graph_waypoint_hops", o.waypoint_hops)));
  o.stop_probability = c.GetDouble("nav.graph_stop_probability", o.stop_probability);
  o.reach_probability = c.GetDouble("nav.graph_reach_probability", o.reach_probability);
  std::string why;
  if (!o.IsValid(&why)) throw InputError(c.source(), "nav.graph_*", why);
  return o;
}

std::vector<TunedParameter> CalibrationParameters(Method method, const Config& config) {
  switch (Spec(method).family) {
    case MethodFamily::kGraphPlanner: {
      const auto o = GraphOptions(method, config);
      std::vector<TunedParameter> params = {
          {"nav.graph_stop_probability", 0.1, 0.99, o.stop_probability},
          {"nav.graph_waypoint_hops", 1, 8, static_cast<double>(o.waypoint_hops)}};
      // The oracle controller walks to its waypoints without asking f† whether they are reachable.
      if (!o.oracle_controller)
        params.push_back({"nav.graph_reach_probability", 0.5, 0.99, o.reach_probability});
      return params;
    }
    case MethodFamily::kPotential: {
      const auto o = PotentialOptions(method, config);
      std::vector<TunedParameter> params = {{"nav.stop_threshold", 0.5, 10.0, o.stop_threshold},
                                            {"nav.repulsor_radius", 0.5, 6.0, o.repulsor_radius}};
      // With both terms on, their balance matters as well (the house's SR on seed 2000: 0.88 at
      // weight 1, 0.94 at 2); with one term off, the weight only scales the potential.
      if (o.attractor && o.repulsor) params.push_back({"nav.repulsor_weight", 0.25, 5.0, o.repulsor_weight});
      return params;
    }
    case MethodFamily::kRandom:
    case MethodFamily::kOracle:
      break;
  }
  return {};
}

}  // namespace o4a::nav
