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

std::vector<std::uint64_t> shardSeeds(const std::vector<std::uint64_t>& seeds, std::size_t shard,
                                      std::size_t shards) {
  const std::size_t base = seeds.size() / shards, longer = seeds.size() % shards;
  const std::size_t begin = shard * base + std::min(shard, longer);
  const std::size_t count = base + (shard < longer ? 1 : 0);
  return {seeds.begin() + static_cast<std::ptrdiff_t>(begin),
          seeds.begin() + static_cast<std::ptrdiff_t>(begin + count)};
}

WorkflowPlan makeWorkflowPlan(const batch::RunPlan& run, const fs::path& experiment,
                              const fs::path& output, const WorkflowSettings& settings) {
  WorkflowPlan plan;
  plan.experiment = fs::absolute(experiment).lexically_normal();
  plan.output = fs::absolute(output).lexically_normal();
  plan.experiment_name = run.experiment_name;
  WorkflowStage report{kReportStage, "report", {}, {}, 0, 0, {}};
  for (const batch::RunStage& s : run.stages) {
    WorkflowStage stage{s.id, ruleOf(s.kind), s.needs, s.id, 0, 0, {}};
    if (s.kind == batch::RunStageKind::crowd) {
      const std::size_t shards =
          std::max<std::size_t>(1, std::min(settings.crowd_shards, s.crowd_seeds.size()));
      stage.needs.clear();
      for (std::size_t j = 0; j < shards; ++j) {
        WorkflowStage shard{
            s.id + "-shard-" + std::to_string(j + 1) + "-of-" + std::to_string(shards),
            "crowd_shard",
            s.needs,
            s.id,
            j,
            shards,
            shardSeeds(s.crowd_seeds, j, shards)};
        stage.needs.push_back(shard.id);
        plan.stages.push_back(std::move(shard));
      }
      stage.shards = shards;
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
                      {"seeds", s.seeds}});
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
      plan.stages.push_back({s.at("id").get<std::string>(), s.at("rule").get<std::string>(),
                             s.at("needs").get<std::vector<std::string>>(),
                             s.at("run_stage").get<std::string>(), s.at("shard").get<std::size_t>(),
                             s.at("shards").get<std::size_t>(),
                             s.at("seeds").get<std::vector<std::uint64_t>>()});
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
