#pragma once
// An experiment as a workflow: the stages of `privmap run` (privmap/experiment/run_stage.hpp)
// with each crowd study split into shards by seed, a merge per crowd study and a final report,
// each stage one job of a workflow engine (Snakemake: batch/workflow/snakemake/Snakefile).
//
// plan.json (written by `privmap plan` into <run folder>/workflow/):
//   {"format": "privmap-workflow-plan", "version": 1, "experiment": <absolute path>,
//    "experiment_name": …, "output": <absolute path of the run folder>,
//    "stages": [{"id", "rule", "needs": [ids], "run_stage": <run stage id>,
//                "shard": j, "shards": n, "seeds": [...], "first_query", "queries"}, …]}
// rules: roadmap, labels, sweep (or sweep_shard and sweep_merge), crowd_shard, crowd_merge,
// report. Stages come after those
// they need; the last is "report", which needs every other stage.

#include <cstdint>
#include <filesystem>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "privmap/experiment/run_stage.hpp"

namespace privmap::workflow {

struct WorkflowSettings {
  /// Shards per crowd study (at most one per seed): each shard runs every size of its seeds,
  /// so each seed's crowd still grows from its smaller sizes (nested_crowd.hpp).
  std::size_t crowd_shards = 4;
  /// Shards per weight study, split by query (at most one per query): each shard draws the
  /// study's queries, connects and answers only its range.
  std::size_t sweep_shards = 1;
};

struct WorkflowStage {
  std::string id;
  std::string rule;                   ///< roadmap, labels, sweep, crowd_shard, crowd_merge, report
  std::vector<std::string> needs;     ///< ids of stages of this plan
  std::string run_stage;              ///< the run stage it runs (empty for the report)
  std::size_t shard = 0, shards = 0;  ///< *_shard: which of how many (0-based); *_merge: how many
  std::vector<std::uint64_t> seeds;   ///< crowd_shard: the seeds it runs
  std::size_t first_query = 0, queries = 0;  ///< sweep_shard: the range of queries it answers
};

struct WorkflowPlan {
  std::filesystem::path experiment, output;  ///< absolute
  std::string experiment_name;
  std::vector<WorkflowStage> stages;
  const WorkflowStage* find(const std::string& id) const;
};

/// The id of the final stage.
inline constexpr const char* kReportStage = "report";

/// The workflow of a run plan. `experiment` and `output` are made absolute (jobs may start in
/// another folder, on another node of a shared filesystem).
WorkflowPlan makeWorkflowPlan(const batch::RunPlan& run, const std::filesystem::path& experiment,
                              const std::filesystem::path& output,
                              const WorkflowSettings& settings);

/// Shard `shard` of `shards` of `count` items, as [first, first + size): contiguous, the first
/// count % shards shards one item longer.
struct ShardRange {
  std::size_t first = 0, size = 0;
};
ShardRange shardRange(std::size_t count, std::size_t shard, std::size_t shards);
/// The seeds of shard `shard` of `shards` (shardRange of the seeds).
std::vector<std::uint64_t> shardSeeds(const std::vector<std::uint64_t>& seeds, std::size_t shard,
                                      std::size_t shards);

nlohmann::json planJson(const WorkflowPlan& plan);
/// InputError "<file>: <field>: …" for a file that is not a plan privmap wrote.
WorkflowPlan readPlan(const std::filesystem::path& file);

/// <run folder>/workflow/plan.json
std::filesystem::path planFile(const std::filesystem::path& output);
/// Where a stage's receipt lives, relative to <run folder>/workflow: stages/<rule>/<id>.json
/// (the Snakefile names the same paths).
std::filesystem::path receiptPath(const WorkflowStage& stage);

}  // namespace privmap::workflow
