#include "privmap/cli/sweep_command.hpp"

#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "privmap/cli/commands.hpp"
#include "privmap/cli/front_command.hpp"
#include "privmap/cli/option_checks.hpp"
#include "privmap/cli/progress_bar.hpp"
#include "privmap/cli/stage_file_inputs.hpp"
#include "privmap/labels/privacy_cost.hpp"

namespace privmap::batch {

using nlohmann::json;

void printWeightTable(const json& summary, std::ostream& out) {
  out << "  weight  solved  violation mean  median   length mean  ratio mean\n";
  const auto num = [](const json& v) { return v.is_null() ? std::nan("") : v.get<double>(); };
  for (const auto& w : summary["weights"]) {
    char row[160];
    std::snprintf(row, sizeof row, "  %6g  %3zu/%-3zu  %14.4f  %6.4f  %12.3f  %10.3f\n",
                  w["weight"].get<double>(), w["solved"].get<std::size_t>(),
                  w["queries"].get<std::size_t>(), num(w["violation_fraction"]["mean"]),
                  num(w["violation_fraction"]["median"]), num(w["length"]["mean"]),
                  num(w["length_ratio_mean"]));
    out << row;
  }
}

std::string SweepSummaryLine::line() const {
  std::string s = "sweep: " + describeSweep(run);
  if (!output.empty()) s += " -> " + output.string();
  return s;
}

SweepSummaryLine sweepCommand(const SweepOptions& options, std::ostream& out) {
  requireValidSweepSettings(options);
  requireSafeStageOutput(options);
  const StageFileInputs in(options);
  const StageFolderInputs inputs = in.folderInputs(
      sweepInputsHash(in.scene_file, in.roadmap.checksum, in.labels.checksum, options));
  OutputFolder folder(options.output, inputs.inputs);  // refuses a folder of other results first

  SweepSummaryLine summary{
      runSweepStage(in.scene, in.roadmap, in.labels, options, progressBars(true), in.names),
      options.output};
  const json table = writeSweepFolder(folder, summary.run, options, inputs);
  folder.commit();

  out << summary.line() << '\n';
  printWeightTable(table, out);
  return summary;
}

void addSweepCommand(CLI::App& app, const std::string& command_line) {
  auto* cmd = app.add_subcommand("sweep",
                                 "Answer random queries for every privacy weight on cached labels");
  struct Args {
    SweepOptions options;
    std::string weights = formatPrivacyWeights(paperWeights());
    double queries = 100;  // checked as a number, so "-5" and "1e12" get the same clear words
    std::filesystem::path from_front;
  };
  auto args = std::make_shared<Args>();
  args->options.command = command_line;
  args->options.focus_field = "--";
  cmd->add_option("--scene", args->options.scene, "Scene YAML")->required();
  cmd->add_option("--roadmap", args->options.roadmap, "Roadmap file")->required();
  cmd->add_option("--labels", args->options.labels, "Label file of the roadmap")->required();
  cmd->add_option("--weights", args->weights, "Privacy weights, |w| >= 1, comma-separated")
      ->capture_default_str();
  cmd->add_option("--queries", args->queries, "Random start/goal pairs")->capture_default_str();
  cmd->add_option("--seed", args->options.seed, "Seed of the queries")
      ->check(wholeNumber())
      ->capture_default_str();
  cmd->add_flag("--query-vertices", args->options.query_vertices,
                "Start and goal among roadmap vertices (no connection edges)");
  cmd->add_flag("--save-paths", args->options.save_paths, "Also write paths.jsonl");
  cmd->add_option("--cameras", args->options.focus.cameras,
                  "Which of the labels' cameras the weights see (default: all)")
      ->delimiter(',');
  cmd->add_option("--targets", args->options.focus.targets,
                  "People (regions) the weights seek or avoid; the others as --others-weight")
      ->delimiter(',');
  cmd->add_option("--others-weight", args->options.focus.others_weight,
                  "Weight of seeing the people who are not targets (1: ignored)")
      ->capture_default_str();
  addThreadsOption(*cmd, args->options.threads);
  addAllowLargeFlag(*cmd, args->options.allow_large);
  cmd->add_option("-o,--output", args->options.output, "Output folder")->required();
  cmd->add_option("--from-front", args->from_front,
                  "Answer the weights from a front folder's hulls (privmap front): no search");
  cmd->callback([args, cmd] {
    args->options.weights = parsePrivacyWeights(args->weights, "--weights");
    require(checkQueryCount(args->queries, args->options.allow_large), "--queries",
            kCommandLineLiftHint);
    args->options.queries = static_cast<std::size_t>(args->queries);
    if (!args->from_front.empty()) {
      const GivenQuerySettings given{cmd->count("--queries") > 0, cmd->count("--seed") > 0,
                                     cmd->count("--query-vertices") > 0};
      sweepFromFrontCommand(args->options, args->from_front, given, std::cout);
      return;
    }
    sweepCommand(args->options, std::cout);
  });
}

}  // namespace privmap::batch
