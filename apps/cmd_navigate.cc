// o4a navigate eval | calibrate: the paper's Table I on our maps, for O4A, its ablations and
// the baselines, with every method's thresholds tunable by NLopt under the same budget.
#include <CLI/CLI.hpp>
#include <fstream>
#include <iostream>
#include <sstream>

#include "app_context.h"
#include "commands.h"
#include "navigation_robustness.h"
#include "o4a/core/config.h"
#include "o4a/core/dataset.h"
#include "o4a/core/embeddings_file.h"
#include "o4a/core/environment_slice.h"
#include "o4a/core/errors.h"
#include "o4a/core/progress.h"
#include "o4a/core/temp_files.h"
#include "o4a/core/threads.h"
#include "o4a/learn/models.h"
#include "o4a/learn/torch_runtime.h"
#include "o4a/navigator/calibration.h"
#include "o4a/navigator/evaluation.h"
#include "o4a/navigator/evaluation_setup.h"
#include "o4a/navigator/goal_coverage.h"
#include "o4a/navigator/methods.h"
#include "o4a/sim/episode_sampler.h"
#include "o4a/sim/map_loader.h"
#include "o4a/sim/moved_furniture.h"
#include "o4a/sim/simulator.h"
#include "o4a/viz/image_io.h"
#include "o4a/viz/navigation_report.h"
#include "option_checks.h"
#include "report_files.h"
#include "stages.h"

namespace o4a::app {

namespace {

// One map's evaluation environment, with the simulator world its environments run in.
struct MapSetup {
  std::unique_ptr<sim::World> world;
  nav::EvaluationEnvironment view;
};

// The bundle's config (or --config), with the nav.* keys of configs/demo.yaml that it lacks
// (bundles trained before the navigator existed), so --set nav.KEY works on every bundle.
Config NavigationConfig(const NavigateRequest& args) {
  return LoadBundleConfig(args.bundle, args.config, args.set, {"nav"});
}

// tuned.yaml (method → key → value), or an empty config without --tuned.
Config LoadTuned(const std::string& path) {
  return path.empty() ? Config() : Config::Load(path, nav::TunedSchema());
}

// The true poses of one environment's frames in the dataset of --data.
std::vector<Pose2> DatasetPoses(const std::string& data_path, const std::string& env) {
  const DatasetReader data = DatasetReader::Open(data_path);
  const int k = data.FindEnvironment(env);
  if (k < 0) throw InputError(data_path, "envs", "has no environment '" + env + "'");
  return data.GroundTruthPoses(k);
}

// The true positions of the graph's nodes, for ving_oracle's controller.
std::vector<Point2> NodePositions(const std::vector<Pose2>& frames, const std::string& data_path,
                                  const std::string& env, std::int64_t nodes) {
  if (data_path.empty())
    throw InputError("--data", "",
                     "ving_oracle needs the dataset the graph was built from (the nodes' true poses)");
  if (static_cast<std::int64_t>(frames.size()) != nodes)
    throw InputError(data_path, "envs/" + env,
                     "has " + std::to_string(frames.size()) + " frames, the graph " + std::to_string(nodes) +
                         " nodes: not the graph's dataset");
  std::vector<Point2> out;
  for (const Pose2& p : frames) out.push_back(p.position());
  return out;
}

MapSetup Setup(const std::string& map, const NavigateRequest& args,
               const std::shared_ptr<const learn::Models>& models, const Config& config,
               const std::vector<nav::Method>& methods) {
  MapSetup m;
  const auto sim_options =
      sim::SimulatorOptions::FromConfig(config, sim::SimulatorOptions::Phase::kNavigation);
  if (args.changes > 0) {
    sim::FurnitureChanges changes;
    auto collected = std::make_shared<const sim::OccupancyMap>(sim::ResolveMap(map, MapsDir()));
    m.world = std::make_unique<sim::World>(
        sim::MoveFurniture(*collected, args.changes, sim_options.agent_radius_m, args.seed, &changes),
        sim_options, map, collected);
    std::cout << map << ": " << changes.BriefReport() << "\n";
  } else {
    m.world = MakeWorld(map, sim_options);
  }
  nav::EvaluationEnvironment& v = m.view;
  v.map = map;
  v.env = !args.env.empty() ? args.env : m.world->map().name();  // the dataset's name for it
  const sim::World* world = m.world.get();
  v.make_environment = [world] { return std::make_unique<sim::Simulator>(*world); };
  v.forward_step_m = world->options().forward_step_m;
  v.rotate_step_deg = world->options().rotate_step_deg;
  v.latent = nav::MakeModelsLatent(models, v.env);
  if (!args.data.empty()) v.frame_poses = DatasetPoses(args.data, v.env);
  if (!nav::ReadsGraph(methods)) return m;
  const std::string graph_path = args.graph.empty() ? args.bundle + "/graph.h5" : args.graph;
  const std::string emb_path = args.embeddings.empty() ? args.bundle + "/embeddings.h5" : args.embeddings;
  const ConnectivityGraph g = ReadGraphH5(graph_path);
  const Embeddings e = ReadEmbeddings(emb_path);
  if (g.num_nodes() != e.num) throw InputError(graph_path, "nodes", "does not match " + emb_path);
  const NodeRange nodes = EnvironmentRange(e, v.env, emb_path);
  nav::AttachGraph(g, e, nodes,
                   nav::Includes(methods, nav::Method::kVingOracle)
                       ? NodePositions(v.frame_poses, args.data, v.env, nodes.size())
                       : std::vector<Point2>{},
                   methods, config, &v);
  return m;
}

std::vector<nav::EpisodeSpec> Episodes(const sim::World& world, int per_bin, std::uint64_t seed) {
  sim::EpisodeSamplerOptions o;
  o.episodes_per_bin = per_bin;
  const sim::EpisodeSet set = sim::SampleEpisodes(world, o, seed);
  std::vector<nav::EpisodeSpec> out;
  for (const auto& e : set.episodes) out.push_back({set.bins[e.bin].name, e.start, e.goal, e.geodesic_m});
  return out;
}

// A summary as the report holds it: every metric column of the navigator, by its JSON name.
viz::EpisodeGroup ReportGroup(const nav::MetricSummary& s) {
  viz::EpisodeGroup g;
  g.episodes = s.episodes;
  for (const auto& c : nav::kMetricColumns)
    g.metrics.push_back({c.name, {(s.*c.summary).mean, (s.*c.summary).ci95}});
  return g;
}

nlohmann::json EpisodeJson(const nav::EpisodeResult& r, const std::string& map, int goal_coverage) {
  nlohmann::json j = {{"method", r.method},
                      {"map", map},
                      {"bin", r.spec.bin},
                      {"start", {r.spec.start.x, r.spec.start.y, r.spec.start.theta}},
                      {"goal", {r.spec.goal.x, r.spec.goal.y, r.spec.goal.theta}},
                      {"d0", r.spec.geodesic_m},
                      {"status", nav::NavStatusName(r.status)},
                      {"steps", r.steps},
                      {"blocked_decisions", r.blocked_decisions},
                      {"path_length", r.outcome.path_length},
                      {"success", r.metrics.success},
                      {"ssr", r.metrics.ssr},
                      {"spl", r.metrics.spl},
                      {"soft_spl", r.metrics.soft_spl},
                      {"dtg", Number(r.metrics.dtg)},
                      {"collisions", r.outcome.collisions}};
  if (goal_coverage >= 0) j["goal_coverage"] = goal_coverage;
  nlohmann::json poses = nlohmann::json::array(), actions = nlohmann::json::array(),
                 potentials = nlohmann::json::array(), attractors = nlohmann::json::array(),
                 goal_distances = nlohmann::json::array(), collided = nlohmann::json::array();
  for (const auto& t : r.trace) {
    if (t.collided) collided.push_back(poses.size());
    poses.push_back({t.pose.x, t.pose.y, t.pose.theta});
    actions.push_back(static_cast<int>(t.action));
    nlohmann::json p = nlohmann::json::array();
    for (double v : t.potentials) p.push_back(Number(v));
    potentials.push_back(p);
    nlohmann::json a = nlohmann::json::array();
    for (double v : t.attractors) a.push_back(Number(v));
    attractors.push_back(a);
    goal_distances.push_back(Number(t.goal_distance));
  }
  j["poses"] = poses;
  j["actions"] = actions;
  j["potentials"] = potentials;
  j["attractors"] = attractors;
  j["goal_distances"] = goal_distances;
  j["collided_steps"] = collided;
  return j;
}

}  // namespace

viz::NavigationReport RunNavigateEval(const NavigateRequest& request) {
  const NavigateRequest* args = &request;
  const std::vector<nav::Method> methods = nav::ParseMethods(args->methods, "--methods");
  std::vector<std::string> names;  // the reports' keys
  for (const auto m : methods) names.push_back(nav::MethodName(m));
  learn::SetTorchThreads(1);  // episodes run in parallel instead
  std::shared_ptr<const learn::Models> models = learn::Models::Load(args->bundle);
  const Config base = NavigationConfig(*args);
  const Config tuned = LoadTuned(args->tuned);
  const int threads = ThreadsOrAllCores(args->threads);
  nav::EpisodeOptions eo;
  eo.max_steps = args->max_steps;
  eo.keep_trace = !args->no_trace;
  EnsureParentDir(args->out + "/x");
  const std::string jsonl_path = args->out + "/episodes.jsonl";
  TempFileGuard jsonl_guard(jsonl_path + ".partial");
  std::ofstream jsonl(jsonl_path + ".partial");
  if (!jsonl) throw IoError(jsonl_path + ".partial", "", "cannot open for writing");
  std::map<std::string, std::map<std::string, std::vector<nav::EpisodeMetrics>>> by_method_bin,
      by_method_coverage;
  const nav::GoalCoverageOptions coverage_options;
  for (const auto& map : args->maps) {
    const MapSetup m = Setup(map, *args, models, base, methods);
    const auto episodes = Episodes(*m.world, args->episodes_per_bin, args->seed);
    std::cerr << map << ": " << episodes.size() << " episodes per method\n";
    std::vector<int> coverage(episodes.size(), -1);  // frames of --data near each goal (-1: no --data)
    if (!m.view.frame_poses.empty()) {
      std::vector<Pose2> goals;
      for (const auto& e : episodes) goals.push_back(e.goal);
      coverage = nav::CountCoveringFrames(m.view.frame_poses, goals, coverage_options);
    }
    ProgressBar bar("navigate " + map, std::cerr, IsTerminal(std::cerr));
    int done = 0;  // episodes of the methods before this one
    const int total = static_cast<int>(episodes.size() * methods.size());
    for (const auto method : methods) {
      const std::string name = nav::MethodName(method);
      const Config c = args->tuned.empty() ? base : nav::WithTuned(base, tuned, method);
      const auto results = nav::RunEpisodes(
          m.view, method, c, episodes, eo, threads, args->seed, [&](int mine, int successes) {
            bar.Update(done + mine, total,
                       name + " SR so far " + Fmt(static_cast<double>(successes) / mine, 3));
          });
      done += static_cast<int>(episodes.size());
      for (std::size_t i = 0; i < results.size(); ++i) {
        const auto& r = results[i];
        jsonl << EpisodeJson(r, map, coverage[i]).dump() << "\n";
        by_method_bin[name][r.spec.bin].push_back(r.metrics);
        by_method_bin[name]["overall"].push_back(r.metrics);
        if (coverage[i] >= 0) by_method_coverage[name][nav::CoverageBucket(coverage[i])].push_back(r.metrics);
      }
    }
    bar.Finish();
  }
  jsonl.close();
  if (!jsonl || std::rename((jsonl_path + ".partial").c_str(), jsonl_path.c_str()) != 0)
    throw IoError(jsonl_path, "", "cannot write or move the finished file into place");
  jsonl_guard.Release();
  viz::NavigationReport report;
  report.bundle = args->bundle;
  report.maps = args->maps;
  report.episodes_per_bin = args->episodes_per_bin;
  report.max_steps = args->max_steps;
  report.seed = args->seed;
  report.tuned = args->tuned;
  report.methods = names;
  for (const auto& method : names)
    for (const auto& [bin, metrics] : by_method_bin[method])
      report.bins[method][bin] = ReportGroup(nav::Summarise(metrics));
  if (!by_method_coverage.empty()) {  // with --data: the metrics by how well the dataset covers the goal
    report.has_coverage = true;
    report.coverage_dataset = args->data;
    report.coverage_radius_m = coverage_options.radius_m;
    report.coverage_heading_deg = coverage_options.heading_deg;
    report.coverage_buckets = nav::CoverageBucketNames();
    for (const auto& method : names)
      for (const auto& [bucket, metrics] : by_method_coverage[method])
        report.coverage[method][bucket] = ReportGroup(nav::Summarise(metrics));
  }
  WriteJson(args->out + "/navigation_report.json", viz::NavigationReportJson(report));
  if (report.has_coverage) WriteJson(args->out + "/goal_coverage.json", viz::GoalCoverageJson(report));
  viz::WritePng(viz::NavigationEndingsFigure(report), args->out + "/navigation_endings.png");
  WriteTextAtomically(args->out + "/navigation_report.md", viz::NavigationReportMarkdown(report));
  std::cout << viz::NavigationTableMarkdown(report) << "wrote " << args->out << "/navigation_report.md\n";
  return report;
}

void AddNavigateCommands(CLI::App& app) {
  auto args = std::make_shared<NavigateRequest>();
  auto* nav_cmd =
      app.add_subcommand("navigate", "Navigation: evaluate O4A and the baselines, tune their thresholds");
  nav_cmd->require_subcommand(1);
  auto common = [&](CLI::App* c) {
    c->add_option("--bundle", args->bundle, "Model bundle (h, f†, f, p+ for each map)")->required();
    c->add_option("--map", args->maps, "Map(s) to navigate (built-in name or YAML; repeatable)")->required();
    c->add_option("--env", args->env,
                  "The bundle's environment name for the map (default: the map's own name)");
    c->add_option("--graph", args->graph, "graph.h5 for sptm, ving and o4a_graph (default: BUNDLE/graph.h5)");
    c->add_option("--embeddings", args->embeddings,
                  "embeddings.h5 of the graph's nodes (default: BUNDLE/embeddings.h5)");
    c->add_option("--data", args->data,
                  "The dataset the bundle was trained on: its frames' true poses, which ving_oracle walks "
                  "to and the report's success by goal coverage counts");
    c->add_option("--config", args->config, "Config YAML (default: the bundle's own)");
    c->add_option("--set", args->set, "Override a config key: key=value (repeatable)");
    c->add_option("--episodes-per-bin", args->episodes_per_bin, "Episodes per difficulty bin and map")
        ->check(PositiveCount())
        ->capture_default_str();
    c->add_option("--max-steps", args->max_steps, "Step limit of an episode (paper: 500)")
        ->check(PositiveCount())
        ->capture_default_str();
    c->add_option("--threads", args->threads, "Episodes run in parallel (default: all cores)")
        ->check(PositiveCount());
  };
  auto* eval = nav_cmd->add_subcommand(
      "eval", "Table I: SR, SSR, SPL, soft-SPL, DTG, collisions, CFT per method and bin");
  common(eval);
  eval->add_option(
          "--methods", args->methods,
          "Comma-separated: o4a,random,sptm,ving,no_repulsor,no_attractor,oracle,o4a_graph (O4A with "
          "the attractor read off the graph: o4a's variant, not the paper's graph-free O4A),ving_oracle "
          "(ViNG as the paper ran it: the ground truth walks between its waypoints; needs --data)")
      ->capture_default_str();
  eval->add_option("--seed", args->seed, "Episode seed (keep it apart from calibration's)")
      ->capture_default_str();
  eval->add_option("--tuned", args->tuned, "tuned.yaml from `o4a navigate calibrate`");
  eval->add_flag("--no-trace", args->no_trace, "Leave poses/actions/potentials out of episodes.jsonl");
  eval->add_option("--changes", args->changes,
                   "Moved furniture: remove up to K small obstacles and add K boxes after the collection "
                   "(reproducible from --seed; the paper's semi-static objects)")
      ->check(CLI::NonNegativeNumber);
  eval->add_option("--out", args->out, "Output folder: navigation_report.md/.json, episodes.jsonl")
      ->required();
  eval->callback([args] { RunNavigateEval(*args); });

  auto conditions = std::make_shared<std::vector<std::string>>(RobustnessConditionNames());
  auto* robust = nav_cmd->add_subcommand(
      "robustness",
      "SR per bin in a world that changed after learning: one eval per condition (actuation noise scale, "
      "moved furniture, time of day, cameras), with configs/realistic.yaml's levels; a table and a picture");
  common(robust);
  robust
      ->add_option("--conditions", *conditions,
                   "Comma-separated: exact, actuationS (LoCoBot noise at scale S, sliding on), changesK "
                   "(K obstacles moved), light (another time of day), cameras (exposure, white balance, "
                   "noise, blur)")
      ->delimiter(',')
      ->capture_default_str();
  robust->add_option("--methods", args->methods,
                     "Comma-separated methods, as eval's; the picture shows the first");
  robust->add_option("--seed", args->seed, "Episode seed")->capture_default_str();
  robust
      ->add_option("--out", args->out,
                   "Output folder: robustness.md/.json/.png, and each condition's navigate eval in OUT/NAME")
      ->required();
  robust->callback([args, conditions, robust] {
    if (robust->count("--methods") == 0) args->methods = "o4a";
    args->no_trace = true;
    const auto rows = RunRobustness(*args, *conditions);
    std::cout << RobustnessMarkdown(rows) << "wrote " << args->out << "/robustness.md\n";
  });

  auto* cal = nav_cmd->add_subcommand(
      "calibrate",
      "Tune a method's thresholds on validation episodes with NLopt (BOBYQA), maximising mean SPL");
  common(cal);
  cal->add_option("--method", args->method,
                  "o4a, no_repulsor, no_attractor, o4a_graph, sptm, ving or ving_oracle")
      ->capture_default_str();
  cal->add_option("--budget", args->budget,
                  "Evaluations of the objective (each one runs every validation episode)")
      ->check(PositiveCount())
      ->capture_default_str();
  cal->add_option("--seed", args->seed, "Validation episode seed (default 2000, apart from eval's 1000)");
  cal->add_option("--out", args->out, "tuned.yaml to write (other methods' entries in it are kept)")
      ->required();
  cal->callback([args] {
    if (args->seed == 1000) args->seed = 2000;
    const nav::Method method = nav::ParseMethod(args->method, "--method");
    learn::SetTorchThreads(1);
    std::shared_ptr<const learn::Models> models = learn::Models::Load(args->bundle);
    const Config base = NavigationConfig(*args);
    const std::vector<nav::TunedParameter> params = nav::CalibrationParameters(method, base);
    if (params.empty()) throw InputError("--method", args->method, "has no thresholds to tune");
    const int threads = ThreadsOrAllCores(args->threads);
    std::vector<MapSetup> setups;
    std::vector<std::vector<nav::EpisodeSpec>> episodes;
    for (const auto& map : args->maps) {
      setups.push_back(Setup(map, *args, models, base, {method}));
      episodes.push_back(Episodes(*setups.back().world, args->episodes_per_bin, args->seed));
    }
    nav::EpisodeOptions eo;
    eo.max_steps = args->max_steps;
    eo.keep_trace = false;
    ProgressBar bar("calibrate " + args->method, std::cerr, IsTerminal(std::cerr));
    int evaluation = 0;
    const auto objective = [&](const std::vector<double>& v) {
      Config c = base;
      for (std::size_t i = 0; i < params.size(); ++i) c.Override(params[i].key, std::to_string(v[i]));
      std::vector<nav::EpisodeMetrics> all;
      for (std::size_t k = 0; k < setups.size(); ++k) {
        for (const auto& r :
             nav::RunEpisodes(setups[k].view, method, c, episodes[k], eo, threads, args->seed))
          all.push_back(r.metrics);
      }
      const double spl = nav::Summarise(all).spl.mean;
      bar.Update(++evaluation, args->budget, "SPL " + Fmt(spl, 3));
      return spl;
    };
    const auto result = nav::Calibrate(params, objective, nav::CalibrationOptions{args->budget});
    bar.Finish();
    // Merge into tuned.yaml: method → key → value.
    std::map<std::string, std::map<std::string, double>> tuned;
    if (std::ifstream(args->out).good()) {
      const Config old = Config::Load(args->out);
      for (const auto& m : nav::Methods())
        for (const std::string& key : nav::TunedKeys())
          if (old.Has(m.name + ("." + key))) tuned[m.name][key] = old.GetDouble(m.name + ("." + key), 0.0);
    }
    for (std::size_t i = 0; i < params.size(); ++i) tuned[args->method][params[i].key] = result.best[i];
    std::ostringstream yaml;
    yaml << "# o4a navigate calibrate: thresholds per method (mean SPL on validation episodes, seed "
         << args->seed << ")\n";
    for (const auto& [m, keys] : tuned) {
      yaml << m << ":\n";
      for (const auto& [k, v] : keys) yaml << "  " << k << ": " << v << "\n";
    }
    WriteTextAtomically(args->out, yaml.str());
    std::cout << result.BriefReport(params) << "\nwrote " << args->out << "\n";
  });
}

}  // namespace o4a::app
