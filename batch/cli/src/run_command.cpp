#include "privmap/experiment/run_command.hpp"

#include <CLI/CLI.hpp>
#include <iostream>

#include "privmap/cli/commands.hpp"
#include "privmap/cli/interrupt.hpp"
#include "privmap/cli/option_checks.hpp"

namespace privmap::batch {

void addRunCommand(CLI::App& app, const std::string& command_line) {
  auto* cmd = app.add_subcommand(
      "run", "Run every stage of an experiment, cached by the hashes of their inputs");
  auto options = std::make_shared<RunOptions>();
  options->command = command_line;
  options->cancelled = interrupted;
  cmd->add_option("experiment", options->experiment, "Experiment YAML")->required();
  cmd->add_option("-o,--output", options->output, "Output folder (default: out/<experiment name>)");
  addThreadsOption(*cmd, options->threads);
  cmd->add_flag("!--no-plots", options->plots, "Do not draw figures (nor pictures)");
  options->pictures = true;
  cmd->add_flag("!--no-pictures", options->pictures,
                "Do not draw the scene and path pictures (headless Chromium)");
  cmd->callback([options] {
    if (!options->plots) options->pictures = false;  // --no-plots: no figures of any kind
    runExperiment(*options, std::cout, std::cerr);
  });
}

}  // namespace privmap::batch
