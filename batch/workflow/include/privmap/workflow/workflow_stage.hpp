#pragma once
// One stage of a workflow plan, as a workflow engine's job runs it (`privmap stage`): the run
// stage (privmap/experiment/run_stage.hpp), a crowd shard or merge (crowd_shard.hpp), or the
// report, which is `privmap run` over the finished cache (every stage found cached; trade-off
// fronts, planner studies, figures and pictures computed there). Then the stage's receipt is
// written atomically, so a receipt exists only once its output does:
//   <run folder>/workflow/stages/<rule>/<id>.json
//   {"format": "privmap-workflow-receipt", "stage", "rule", "experiment_name", "output"
//    (relative to the run folder), "key", "cached"}

#include <ostream>
#include <string>

#include "privmap/experiment/run_command.hpp"
#include "privmap/workflow/workflow_plan.hpp"

namespace privmap::workflow {

/// Runs stage `id` of `plan` (InputError for an id not in it). `options`: the experiment and
/// output are the plan's; threads, cancellation and the command line are the caller's.
/// Stage lines go to `log`, the report's summary line to `out`.
void runWorkflowStage(const WorkflowPlan& plan, const std::string& id, batch::RunOptions options,
                      std::ostream& out, std::ostream& log);

}  // namespace privmap::workflow
