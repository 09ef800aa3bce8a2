#include "privmap/cli/label_command.hpp"

#include <CLI/CLI.hpp>
#include <iostream>

#include "privmap/cli/commands.hpp"
#include "privmap/cli/option_checks.hpp"
#include "privmap/cli/progress_bar.hpp"
#include "privmap/foundation/input_error.hpp"
#include "privmap/foundation/output_path.hpp"

namespace privmap::batch {

std::string LabelSummary::line() const {
  std::string s = "labels: " + describeLabelling(stats, visibility, file_bytes);
  if (!output.empty()) s += " -> " + output.string();
  return s;
}

LabelSummary labelCommand(const LabelCommandOptions& options, std::ostream& out) {
  requireSafeOutput("-o", options.output,
                    {{"--scene", options.scene}, {"--roadmap", options.roadmap}});
  const scenes::LoadedScene scene = scenes::LoadedScene::load(options.scene);
  const roadmap::Roadmap r = roadmap::loadRoadmap(options.roadmap);
  if (options.resolution) require(checkResolution(*options.resolution), "--resolution", {});
  require(checkSegmentCount(r.graph, options.resolution.value_or(r.info.resolution),
                            options.allow_large),
          "--resolution", kCommandLineLiftHint);
  LabelSettings settings;
  settings.allow_large = options.allow_large;
  settings.visibility = options.visibility;
  settings.resolution = options.resolution;
  settings.cameras = options.cameras;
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

void addLabelCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("label", "Label every roadmap edge with what the camera sees");
  struct Args {
    LabelCommandOptions options;
    VisibilityOptions visibility;
  };
  auto args = std::make_shared<Args>();
  cmd->add_option("--scene", args->options.scene, "Scene YAML")->required();
  cmd->add_option("--roadmap", args->options.roadmap, "Roadmap file of a group of the scene")
      ->required();
  addVisibilityOptions(*cmd, args->visibility,
                       "Longest segment (default: the roadmap's motion-check resolution)");
  cmd->add_option("--cameras", args->options.cameras,
                  "Cameras to look through, by name: the scene's or the robot's (default: the "
                  "group's own, 'camera')")
      ->delimiter(',');
  addThreadsOption(*cmd, args->options.threads);
  addAllowLargeFlag(*cmd, args->options.allow_large);
  cmd->add_flag("--quiet", args->options.quiet, "No progress bar");
  cmd->add_option("-o,--output", args->options.output, "Label file to write")->required();
  cmd->callback([args, cmd] {
    const VisibilityOptions& v = args->visibility;
    args->options.visibility =
        visibilitySettings(v.model, v.occlusion, v.rays, args->options.allow_large);
    if (cmd->count("--resolution")) args->options.resolution = v.resolution;
    labelCommand(args->options, std::cout);
  });
}

}  // namespace privmap::batch
