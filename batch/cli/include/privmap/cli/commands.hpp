#pragma once
// The subcommands of the privmap executable, one per file in batch/cli/src: each adds its
// options to the application and, when chosen, calls the library. `command_line` is the whole
// invocation, recorded in the manifests of the outputs it writes.

#include <string>

namespace CLI {
class App;
}

namespace privmap::batch {

void addInspectCommand(CLI::App& app);  ///< inspect scene|fk|collision|visibility
void addRoadmapCommand(CLI::App& app);  ///< roadmap
void addLabelCommand(CLI::App& app);    ///< label
void addExportCommand(CLI::App& app);   ///< export
void addViewCommand(CLI::App& app);     ///< view
void addSweepCommand(CLI::App& app, const std::string& command_line);  ///< sweep
void addFrontCommand(CLI::App& app, const std::string& command_line);  ///< front
void addAuditCommand(CLI::App& app, const std::string& command_line);  ///< audit
void addRunCommand(CLI::App& app, const std::string& command_line);    ///< run
void addPlanCommand(CLI::App& app);                                    ///< plan
void addStageCommand(CLI::App& app, const std::string& command_line);  ///< stage
void addRobotCommand(CLI::App& app);                                   ///< robot allowed-collisions
void addBenchCommand(CLI::App& app);                                   ///< bench

}  // namespace privmap::batch
