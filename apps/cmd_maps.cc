// o4a maps list | show | export
#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>

#include "app_context.h"
#include "commands.h"
#include "o4a/sim/map_loader.h"
#include "o4a/viz/image_io.h"

namespace o4a::app {

namespace {

struct MapsArgs {
  std::string map;
  std::vector<std::string> maps;
  std::string out;
};

// One row of `maps list`. Only the navigable space is needed: no renderer, scanner or oracle.
void PrintMapRow(const std::string& name, const sim::OccupancyMap& map, const std::string& source,
                 const std::string& notes) {
  sim::NavigableReport report;
  sim::ComputeNavigableSpace(map, sim::SimulatorOptions{}.agent_radius_m, source, &report);
  const auto& g = map.geometry();
  char size[32];
  std::snprintf(size, sizeof size, "%.0fx%.0f", g.width * g.resolution, g.height * g.resolution);
  std::printf("%-14s %9.1f %9.1f %6d %9s  %s\n", name.c_str(), report.navigable_area_m2, report.free_area_m2,
              report.holes, size, notes.c_str());
}

void ListMaps(const std::vector<std::string>& specs) {
  std::printf("%-14s %9s %9s %6s %9s  %s\n", "# name", "area_m2", "free_m2", "holes", "size_m", "notes");
  if (!specs.empty()) {
    for (const auto& spec : specs) {
      const sim::OccupancyMap map = sim::ResolveMap(spec, MapsDir());
      PrintMapRow(map.name(), map, spec, spec);
    }
    return;
  }
  const std::string def = sim::DefaultMapName(MapsDir());
  for (const auto& m : sim::ListBuiltinMaps(MapsDir()))
    PrintMapRow(m.name, sim::LoadMapServerYaml(m.yaml_path), m.yaml_path, m.name == def ? "default" : "");
}

}  // namespace

void AddMapsCommands(CLI::App& app) {
  auto* maps = app.add_subcommand("maps", "Built-in floor plans: list, show, export");
  maps->require_subcommand(1);
  auto args = std::make_shared<MapsArgs>();

  auto* list =
      maps->add_subcommand("list",
                           "One map a line: name, navigable area (m², where the agent's centre may be), "
                           "free area, holes; the built-in maps, the default first, or the MAPs given");
  list->add_option("maps", args->maps, "Maps to describe instead (random:seed=S,area=A,…, map_server YAMLs)");
  list->callback([args] { ListMaps(args->maps); });

  auto* show = maps->add_subcommand(
      "show", "Draw what the importer kept: navigable space, dropped regions, walls, unknown, holes");
  show->add_option("map", args->map, "Built-in name, random:seed=S,area=A, or a map_server YAML")->required();
  show->add_option("--out", args->out, "Output PNG")->required();
  show->callback([args] {
    auto world = MakeWorld(args->map, sim::SimulatorOptions{});
    EnsureParentDir(args->out);
    viz::WritePng(viz::RenderMapFigure(MapFigureFor(*world, "map: " + args->map)), args->out);
    std::cout << "wrote " << args->out << "\n";
  });

  auto* exp = maps->add_subcommand("export", "Write a map (e.g. a random one) as map_server YAML + PGM");
  exp->add_option("map", args->map, "Built-in name, random:seed=S,area=A, or a map_server YAML")->required();
  exp->add_option("--out", args->out, "Output YAML path (the PGM goes beside it)")->required();
  exp->callback([args] {
    EnsureParentDir(args->out);
    sim::SaveMapServerYaml(sim::ResolveMap(args->map, MapsDir()), args->out);
    std::cout << "wrote " << args->out << "\n";
  });
}

}  // namespace o4a::app
