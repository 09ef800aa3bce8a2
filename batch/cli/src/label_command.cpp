#include "privmap/cli/label_command.hpp"

#include "privmap/cli/progress_bar.hpp"
#include "privmap/foundation/input_error.hpp"

namespace privmap::batch {

std::string LabelSummary::line() const {
  std::string s = "labels: " + describeLabelling(stats, visibility, file_bytes);
  if (!output.empty()) s += " -> " + output.string();
  return s;
}

LabelSummary labelCommand(const LabelCommandOptions& options, std::ostream& out) {
  if (options.output == options.roadmap || options.output == options.scene)
    throw InputError("-o: " + options.output.string() +
                     " is an input of this command; choose another output file");
  const scenes::LoadedScene scene = scenes::LoadedScene::load(options.scene);
  const roadmap::Roadmap r = roadmap::loadRoadmap(options.roadmap);
  LabelSettings settings;
  settings.visibility = options.visibility;
  settings.resolution = options.resolution;
  settings.threads = options.threads;
  const LabelResult result = computeLabels(scene, r, settings, progressBars(options.quiet),
                                           options.scene.string(), options.roadmap.string());

  LabelSummary summary;
  summary.stats = result.stats;
  summary.visibility = options.visibility;
  summary.file_bytes = saveLabels(options.output, result.info, result.labels);
  summary.output = options.output;
  out << summary.line() << '\n';
  return summary;
}

}  // namespace privmap::batch
