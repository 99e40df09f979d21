// o4a: the command-line tool. Thin subcommands over the libraries; every InputError
// is caught here and printed once.
#include <CLI/CLI.hpp>
#include <iostream>

#include "commands.h"
#include "o4a/core/errors.h"

int main(int argc, char** argv) {
  CLI::App app{
      "o4a — One-4-All neural potential fields for image-goal navigation, and an offline\n"
      "toolkit that audits what was learned against ground-truth maps.\n"
      "Built-in maps: `o4a maps list`. Every subcommand has --help."};
  app.require_subcommand(1);
  app.set_help_all_flag("--help-all", "Show help for every subcommand");
  o4a::app::AddMapsCommands(app);
  o4a::app::AddRenderCommand(app);
  o4a::app::AddCollectCommand(app);
  o4a::app::AddImportCommand(app);
  o4a::app::AddTrainCommands(app);
  o4a::app::AddGraphCommands(app);
  o4a::app::AddNavigateCommands(app);
  o4a::app::AddAuditCommands(app);
  o4a::app::AddTopologyCommand(app);
  o4a::app::AddPointsCommands(app);
  o4a::app::AddDemoCommand(app);
  o4a::app::AddVersionCommand(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const o4a::InputError& e) {
    std::cerr << "o4a: error: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
