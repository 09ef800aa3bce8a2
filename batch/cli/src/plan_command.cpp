// `privmap plan EXPERIMENT -o DIR`: the experiment as a workflow (privmap/workflow/
// workflow_plan.hpp), written to DIR/workflow/plan.json for the Snakefile
// (batch/workflow/snakemake/Snakefile); DIR is claimed for the experiment as `privmap run`
// claims it. A bad experiment fails here, before any job is submitted.

#include <CLI/CLI.hpp>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>

#include "privmap/cli/commands.hpp"
#include "privmap/experiment/run_stage.hpp"
#include "privmap/foundation/atomic_file.hpp"
#include "privmap/workflow/workflow_plan.hpp"

namespace privmap::batch {

void addPlanCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "plan", "Write an experiment's stages and shards as a workflow plan (for Snakemake)");
  struct Options {
    RunOptions run;
    workflow::WorkflowSettings workflow;
  };
  auto options = std::make_shared<Options>();
  cmd->add_option("experiment", options->run.experiment, "Experiment YAML")->required();
  cmd->add_option("-o,--output", options->run.output,
                  "Run folder (default: out/<experiment name>), as for privmap run");
  cmd->add_option("--crowd-shards", options->workflow.crowd_shards,
                  "Shards per crowd study, split by seed (at most one per seed)")
      ->check(CLI::Range(std::size_t{1}, std::size_t{100000}))
      ->capture_default_str();
  cmd->add_option("--sweep-shards", options->workflow.sweep_shards,
                  "Shards per weight study, split by query (at most one per query)")
      ->check(CLI::Range(std::size_t{1}, std::size_t{100000}))
      ->capture_default_str();
  cmd->callback([options] {
    const RunPlan run = planRun(options->run.experiment);
    const std::filesystem::path root = prepareRunFolder(options->run);
    const workflow::WorkflowPlan plan =
        workflow::makeWorkflowPlan(run, options->run.experiment, root, options->workflow);
    const std::filesystem::path file = workflow::planFile(root);
    std::filesystem::create_directories(file.parent_path());
    writeFileAtomically(file, workflow::planJson(plan).dump(1) + "\n");
    std::map<std::string, std::size_t> rules;
    for (const workflow::WorkflowStage& s : plan.stages) ++rules[s.rule];
    std::cout << "plan " << plan.experiment_name << ": " << plan.stages.size() << " stages (";
    const char* sep = "";
    for (const auto& [rule, count] : rules) {
      std::cout << sep << count << " " << rule;
      sep = ", ";
    }
    std::cout << ") -> " << file.string() << '\n';
  });
}

}  // namespace privmap::batch
