#pragma once
// Each subcommand registers itself on the CLI11 app; the bodies live in cmd_*.cc.
namespace CLI {
class App;
}

namespace o4a::app {

void AddMapsCommands(CLI::App& app);
void AddRenderCommand(CLI::App& app);
void AddCollectCommand(CLI::App& app);
void AddImportCommand(CLI::App& app);
void AddImportRosbagCommand(CLI::App& import);  // o4a import rosbag, beside import one4all
void AddTrainCommands(CLI::App& app);
void AddGraphCommands(CLI::App& app);
void AddDemoCommand(CLI::App& app);
void AddVersionCommand(CLI::App& app);
void AddPointsCommands(CLI::App& app);
void AddAuditCommands(CLI::App& app);
void AddAuditModelCommand(CLI::App& audit);  // o4a audit model, beside audit graph
void AddTopologyCommand(CLI::App& app);
void AddNavigateCommands(CLI::App& app);

}  // namespace o4a::app
