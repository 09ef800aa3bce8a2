#include "privmap/cli/front_command.hpp"

#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "privmap/cli/commands.hpp"
#include "privmap/cli/option_checks.hpp"
#include "privmap/cli/progress_bar.hpp"
#include "privmap/cli/stage_file_inputs.hpp"
#include "privmap/foundation/input_error.hpp"
#include "privmap/foundation/setting_check.hpp"
#include "privmap/labels/privacy_cost.hpp"

namespace privmap::batch {

namespace {

using nlohmann::json;

void printBudgetTable(const json& summary, std::ostream& out) {
  if (!summary.contains("budgets")) return;
  out << "  budget  queries  careful violation  (by weight)  agent violation  (by weight)\n";
  const auto num = [](const json& v) { return v.is_null() ? std::nan("") : v.get<double>(); };
  for (const json& b : summary["budgets"]) {
    char row[160];
    std::snprintf(row, sizeof row, "  %6g  %7zu  %17.4f  %11.4f  %15.4f  %11.4f\n",
                  b["budget"].get<double>(), b["queries"].get<std::size_t>(),
                  num(b["careful_violation_fraction"]["mean"]),
                  num(b["careful_by_weight_violation_fraction_mean"]),
                  num(b["agent_violation_fraction"]["mean"]),
                  num(b["agent_by_weight_violation_fraction_mean"]));
    out << row;
  }
}

}  // namespace

FrontRun frontCommand(const FrontOptions& options, std::ostream& out) {
  requireValidFrontSettings(options);
  requireSafeStageOutput(options);
  const StageFileInputs in(options);
  const StageFolderInputs inputs = in.folderInputs(
      frontInputsHash(in.scene_file, in.roadmap.checksum, in.labels.checksum, options));
  OutputFolder folder(options.output, inputs.inputs);  // refuses a folder of other results first

  FrontRun run =
      runFrontStage(in.scene, in.roadmap, in.labels, options, progressBars(true), in.names);
  const json summary = writeFrontFolder(folder, run, options, inputs);
  folder.commit();
  out << "front: " << describeFronts(run) << " -> " << options.output.string() << '\n';
  printBudgetTable(summary, out);
  return run;
}

void addFrontCommand(CLI::App& app, const std::string& command_line) {
  auto* cmd = app.add_subcommand(
      "front", "Every privacy weight at once: each query's hull, optionally its full front");
  struct Args {
    FrontOptions options;
    std::string weights = formatPrivacyWeights(paperWeights()), budgets;
    double queries = 100;  // checked as a number, as the sweep checks it
  };
  auto args = std::make_shared<Args>();
  args->options.command = command_line;
  cmd->add_option("--scene", args->options.scene, "Scene YAML")->required();
  cmd->add_option("--roadmap", args->options.roadmap, "Roadmap file")->required();
  cmd->add_option("--labels", args->options.labels, "Label file of the roadmap")->required();
  cmd->add_option("--queries", args->queries, "Random start/goal pairs")->capture_default_str();
  cmd->add_option("--seed", args->options.seed, "Seed of the queries")
      ->check(wholeNumber())
      ->capture_default_str();
  cmd->add_flag("--query-vertices", args->options.query_vertices,
                "Start and goal among roadmap vertices (no connection edges)");
  cmd->add_flag("--full", args->options.full,
                "Also every non-dominated path (BOA*) and the length budgets");
  cmd->add_option("--budgets", args->budgets,
                  "Length budgets (x the agnostic length, > 1; needs --full) [1.05,1.1,1.2,1.4]");
  cmd->add_option("--weights", args->weights, "Weights summarised by lookup, |w| >= 1")
      ->capture_default_str();
  cmd->add_flag("--save-paths", args->options.save_paths, "Also write paths.jsonl");
  addThreadsOption(*cmd, args->options.threads);
  addAllowLargeFlag(*cmd, args->options.allow_large);
  cmd->add_option("-o,--output", args->options.output, "Output folder")->required();
  cmd->callback([args] {
    FrontOptions& o = args->options;
    o.weights = parsePrivacyWeights(args->weights, "--weights");
    require(checkQueryCount(args->queries, o.allow_large), "--queries", kCommandLineLiftHint);
    o.queries = static_cast<std::size_t>(args->queries);
    if (!args->budgets.empty()) {
      if (!o.full)
        throw InputError("--budgets: budgets are answered on the full front; add --full");
      o.budgets = parseLengthBudgets(args->budgets, "--budgets");
    }
    frontCommand(o, std::cout);
  });
}

}  // namespace privmap::batch
