// o4a import one4all DIR --out data.h5 (and o4a import rosbag, cmd_import_rosbag.cc)
#include <CLI/CLI.hpp>
#include <iostream>

#include "app_context.h"
#include "commands.h"
#include "o4a/core/one4all_import.h"

namespace o4a::app {

void AddImportCommand(CLI::App& app) {
  auto* imp = app.add_subcommand("import", "Import datasets collected by other tools");
  imp->require_subcommand(1);
  auto dir = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  auto* one4all = imp->add_subcommand(
      "one4all", "The authors' Python layout: DIR/[env/]traj_k/{images/t.png (front|back), meta/t.json}");
  one4all->add_option("dir", *dir, "Root folder of the one4all data")
      ->required()
      ->check(CLI::ExistingDirectory);
  one4all->add_option("--out", *out, "Output HDF5 dataset")->required();
  one4all->callback([dir, out] {
    EnsureParentDir(*out);
    ProgressBar bar("import", std::cerr, IsTerminal(std::cerr));
    const auto summary = ImportOne4AllDirectory(*dir, *out, bar.AsCallback());
    bar.Finish();
    std::cout << "imported " << summary.BriefReport() << " into " << *out << "\n";
  });
  AddImportRosbagCommand(*imp);
}

}  // namespace o4a::app
