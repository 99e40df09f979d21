// o4a version: this build and the libraries it links.
#include <CLI/CLI.hpp>
#include <iostream>

#include "commands.h"
#include "o4a/analysis/dependencies.h"
#include "o4a/learn/torch_runtime.h"
#include "o4a/navigator/dependencies.h"

namespace o4a::app {

void AddVersionCommand(CLI::App& app) {
  app.add_subcommand("version", "Print the versions of o4a and its libraries")->callback([] {
    std::cout << "o4a " << O4A_VERSION << "\n"
              << "libtorch " << learn::TorchVersion() << "\n"
              << navigator::DependencyVersions() << "\n"
              << analysis::DependencyVersions() << "\n";
  });
}

}  // namespace o4a::app
