#include "privmap/cli/sweep_command.hpp"

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

namespace privmap::batch {

namespace {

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

}  // namespace

std::string SweepSummaryLine::line() const {
  std::string s = "sweep: " + describeSweep(run);
  if (!output.empty()) s += " -> " + output.string();
  return s;
}

SweepSummaryLine sweepCommand(const SweepOptions& options, std::ostream& out) {
  requireValidSweepSettings(options);
  const SweepInputNames names{options.scene.string(), options.roadmap.string(),
                              options.labels.string()};
  const scenes::LoadedScene scene = scenes::LoadedScene::load(options.scene);
  const LabelFile labels = loadLabels(options.labels);
  const roadmap::Roadmap r = roadmap::loadRoadmap(options.roadmap);
  requireSweepInputsMatch(scene, r, labels, names);

  Hasher scene_file;
  scene_file.fileBytes(options.scene);
  const SweepFolderInputs inputs{
      options, scene, r, labels, scene_file.digest(),
      sweepInputsHash(scene_file.digest(), r.checksum, labels.checksum, options)};
  OutputFolder folder(options.output, inputs.inputs);  // refuses a folder of other results first

  SweepSummaryLine summary{runSweepStage(scene, r, labels, options, {}, names), options.output};
  writeSweepFolder(folder, summary.run, inputs);
  folder.commit();

  out << summary.line() << '\n';
  printWeightTable(sweepFolderSummary(summary.run, labels), out);
  return summary;
}

}  // namespace privmap::batch
