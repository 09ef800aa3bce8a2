// `privmap stage PLAN ID`: one stage of a workflow plan, as a Snakemake job runs it
// (privmap/workflow/workflow_stage.hpp): its output into the run folder's cache, then its
// receipt. Ctrl-C or SIGTERM (Slurm's scancel) stops it with nothing half-written.

#include <CLI/CLI.hpp>
#include <iostream>

#include "privmap/cli/commands.hpp"
#include "privmap/cli/interrupt.hpp"
#include "privmap/cli/option_checks.hpp"
#include "privmap/workflow/workflow_stage.hpp"

namespace privmap::batch {

void addStageCommand(CLI::App& app, const std::string& command_line) {
  auto* cmd = app.add_subcommand(
      "stage", "Run one stage of a workflow plan (written by privmap plan) into its run folder");
  struct Options {
    std::filesystem::path plan;
    std::string id;
    RunOptions run;
  };
  auto options = std::make_shared<Options>();
  options->run.command = command_line;
  options->run.cancelled = interrupted;
  options->run.pictures = true;
  cmd->add_option("plan", options->plan, "The plan (<run folder>/workflow/plan.json)")->required();
  cmd->add_option("id", options->id, "The stage's id, as the plan names it")->required();
  addThreadsOption(*cmd, options->run.threads);
  cmd->add_flag("!--no-plots", options->run.plots, "Report: do not draw figures (nor pictures)");
  cmd->add_flag("!--no-pictures", options->run.pictures,
                "Report: do not draw the scene and path pictures (headless Chromium)");
  cmd->callback([options] {
    if (!options->run.plots) options->run.pictures = false;
    const workflow::WorkflowPlan plan = workflow::readPlan(options->plan);
    workflow::runWorkflowStage(plan, options->id, options->run, std::cout, std::cerr);
  });
}

}  // namespace privmap::batch
