#include "privmap/workflow/workflow_plan.hpp"

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>

#include "privmap/foundation/input_error.hpp"

namespace privmap::workflow {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr const char* kPlanFormat = "privmap-workflow-plan";

const char* ruleOf(batch::RunStageKind kind) {
  switch (kind) {
    case batch::RunStageKind::roadmap:
      return "roadmap";
    case batch::RunStageKind::labels:
      return "labels";
    case batch::RunStageKind::sweep:
      return "sweep";
    case batch::RunStageKind::crowd:
      return "crowd_merge";
  }
  return "?";
}

}  // namespace

const WorkflowStage* WorkflowPlan::find(const std::string& id) const {
  for (const WorkflowStage& s : stages)
    if (s.id == id) return &s;
  return nullptr;
}

ShardRange shardRange(std::size_t count, std::size_t shard, std::size_t shards) {
  const std::size_t base = count / shards, longer = count % shards;
  return {shard * base + std::min(shard, longer), base + (shard < longer ? 1 : 0)};
}

std::vector<std::uint64_t> shardSeeds(const std::vector<std::uint64_t>& seeds, std::size_t shard,
                                      std::size_t shards) {
  const ShardRange r = shardRange(seeds.size(), shard, shards);
  return {seeds.begin() + static_cast<std::ptrdiff_t>(r.first),
          seeds.begin() + static_cast<std::ptrdiff_t>(r.first + r.size)};
}

WorkflowPlan makeWorkflowPlan(const batch::RunPlan& run, const fs::path& experiment,
                              const fs::path& output, const WorkflowSettings& settings) {
  WorkflowPlan plan;
  plan.experiment = fs::absolute(experiment).lexically_normal();
  plan.output = fs::absolute(output).lexically_normal();
  plan.experiment_name = run.experiment_name;
  WorkflowStage report{kReportStage, "report", {}, {}};
  const auto shardId = [](const std::string& id, std::size_t j, std::size_t shards) {
    return id + "-shard-" + std::to_string(j + 1) + "-of-" + std::to_string(shards);
  };
  for (const batch::RunStage& s : run.stages) {
    WorkflowStage stage{s.id, ruleOf(s.kind), s.needs, s.id};
    std::size_t shards = 1;
    if (s.kind == batch::RunStageKind::crowd)
      shards = std::max<std::size_t>(1, std::min(settings.crowd_shards, s.crowd_seeds.size()));
    if (s.kind == batch::RunStageKind::sweep)
      shards = std::max<std::size_t>(1, std::min(settings.sweep_shards, s.queries));
    if (s.kind == batch::RunStageKind::crowd || shards > 1) {
      const bool crowd = s.kind == batch::RunStageKind::crowd;
      stage.rule = crowd ? "crowd_merge" : "sweep_merge";
      stage.needs.clear();
      stage.shards = shards;
      for (std::size_t j = 0; j < shards; ++j) {
        WorkflowStage shard{shardId(s.id, j, shards), crowd ? "crowd_shard" : "sweep_shard",
                            s.needs, s.id};
        shard.shard = j;
        shard.shards = shards;
        if (crowd) {
          shard.seeds = shardSeeds(s.crowd_seeds, j, shards);
        } else {
          const ShardRange range = shardRange(s.queries, j, shards);
          shard.first_query = range.first;
          shard.queries = range.size;
        }
        stage.needs.push_back(shard.id);
        plan.stages.push_back(std::move(shard));
      }
    }
    report.needs.push_back(stage.id);
    plan.stages.push_back(std::move(stage));
  }
  plan.stages.push_back(std::move(report));
  return plan;
}

json planJson(const WorkflowPlan& plan) {
  json stages = json::array();
  for (const WorkflowStage& s : plan.stages)
    stages.push_back({{"id", s.id},
                      {"rule", s.rule},
                      {"needs", s.needs},
                      {"run_stage", s.run_stage},
                      {"shard", s.shard},
                      {"shards", s.shards},
                      {"seeds", s.seeds},
                      {"first_query", s.first_query},
                      {"queries", s.queries}});
  return {{"format", kPlanFormat},
          {"version", 1},
          {"experiment", plan.experiment.string()},
          {"experiment_name", plan.experiment_name},
          {"output", plan.output.string()},
          {"stages", std::move(stages)}};
}

WorkflowPlan readPlan(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw InputError(file.string() + ": cannot be read (privmap plan writes it)");
  const json j = json::parse(in, nullptr, /*allow_exceptions=*/false);
  if (!j.is_object() || j.value("format", "") != kPlanFormat || j.value("version", 0) != 1)
    throw InputError(file.string() + ": format: not a privmap workflow plan (version 1)");
  try {
    WorkflowPlan plan;
    plan.experiment = j.at("experiment").get<std::string>();
    plan.output = j.at("output").get<std::string>();
    plan.experiment_name = j.at("experiment_name").get<std::string>();
    for (const json& s : j.at("stages"))
      plan.stages.push_back(
          {s.at("id").get<std::string>(), s.at("rule").get<std::string>(),
           s.at("needs").get<std::vector<std::string>>(), s.at("run_stage").get<std::string>(),
           s.at("shard").get<std::size_t>(), s.at("shards").get<std::size_t>(),
           s.at("seeds").get<std::vector<std::uint64_t>>(), s.at("first_query").get<std::size_t>(),
           s.at("queries").get<std::size_t>()});
    return plan;
  } catch (const json::exception& e) {
    throw InputError(file.string() + ": stages: malformed plan (" + e.what() + ")");
  }
}

fs::path planFile(const fs::path& output) { return output / "workflow" / "plan.json"; }

fs::path receiptPath(const WorkflowStage& stage) {
  return fs::path("stages") / stage.rule / (stage.id + ".json");
}

}  // namespace privmap::workflow
