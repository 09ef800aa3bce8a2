#include "privmap/workflow/workflow_stage.hpp"

#include <nlohmann/json.hpp>

#include "privmap/experiment/run_stage.hpp"
#include "privmap/foundation/atomic_file.hpp"
#include "privmap/foundation/input_error.hpp"
#include "privmap/workflow/crowd_shard.hpp"
#include "privmap/workflow/sweep_shard.hpp"

namespace privmap::workflow {

namespace fs = std::filesystem;
using nlohmann::json;

void runWorkflowStage(const WorkflowPlan& plan, const std::string& id, batch::RunOptions options,
                      std::ostream& out, std::ostream& log) {
  const WorkflowStage* stage = plan.find(id);
  if (!stage)
    throw InputError("--stage: '" + id + "' is not a stage of the plan of experiment '" +
                     plan.experiment_name + "' (" + planFile(plan.output).string() + ")");
  options.experiment = plan.experiment;
  options.output = plan.output;
  batch::RunStageOutput output;
  if (stage->rule == "report") {
    const batch::RunSummary summary = batch::runExperiment(options, out, log);
    output = {summary.report, {}, summary.stages_run == 0};
  } else {
    batch::RunStageRunners runners;
    if (stage->rule == "crowd_shard")
      runners.crowd = [&](const batch::CrowdStageInputs& in) {
        return runCrowdShard(in, stage->shard, stage->shards);
      };
    if (stage->rule == "crowd_merge")
      runners.crowd = [&](const batch::CrowdStageInputs& in) {
        return mergeCrowdShards(in, stage->shards);
      };
    if (stage->rule == "sweep_shard")
      runners.sweep = [&](const batch::SweepStageInputs& in) {
        return runSweepShard(in, stage->shard, stage->shards);
      };
    if (stage->rule == "sweep_merge")
      runners.sweep = [&](const batch::SweepStageInputs& in) {
        return mergeSweepShards(in, stage->shards);
      };
    output = batch::runStage(options, stage->run_stage, log, runners);
  }
  const json receipt = {{"format", "privmap-workflow-receipt"},
                        {"stage", stage->id},
                        {"rule", stage->rule},
                        {"experiment_name", plan.experiment_name},
                        {"output", fs::relative(output.path, plan.output).string()},
                        {"key", output.key.hex()},
                        {"cached", output.cached}};
  const fs::path file = plan.output / "workflow" / receiptPath(*stage);
  fs::create_directories(file.parent_path());
  writeFileAtomically(file, receipt.dump(2) + "\n");
}

}  // namespace privmap::workflow
