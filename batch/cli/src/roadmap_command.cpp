#include "privmap/cli/roadmap_command.hpp"

#include <CLI/CLI.hpp>
#include <chrono>
#include <iostream>
#include <sstream>

#include "privmap/cli/commands.hpp"
#include "privmap/cli/option_checks.hpp"
#include "privmap/cli/progress_bar.hpp"
#include "privmap/foundation/atomic_file.hpp"
#include "privmap/foundation/input_error.hpp"
#include "privmap/foundation/output_path.hpp"
#include "privmap/foundation/text_format.hpp"
#include "privmap/scenes/loaded_scene.hpp"
#include "privmap/scenes/scene_hash.hpp"

namespace privmap::batch {

std::string RoadmapSummary::line() const {
  std::ostringstream s;
  const double share =
      vertices ? 100.0 * static_cast<double>(largest_component) / static_cast<double>(vertices)
               : 0.0;
  s << "roadmap " << group << ": " << vertices << " vertices, " << edges << " edges, " << components
    << (components == 1 ? " component" : " components") << " (largest " << largest_component
    << " = " << fixed(share, 1) << "%), mean degree " << fixed(mean_degree, 2) << ", "
    << fixed(seconds, 1) << " s (" << builder << ", " << threads
    << (threads == 1 ? " thread" : " threads") << ")";
  if (!output.empty()) s << " -> " << output.string();
  return s.str();
}

RoadmapSummary summarize(const roadmap::RoadmapGraph& graph) {
  RoadmapSummary s;
  const roadmap::Components c = roadmap::connectedComponents(graph);
  s.vertices = graph.vertexCount();
  s.edges = graph.edgeCount();
  s.components = c.count;
  s.largest_component = c.largest;
  s.mean_degree =
      s.vertices ? 2.0 * static_cast<double>(s.edges) / static_cast<double>(s.vertices) : 0.0;
  return s;
}

RoadmapSummary buildRoadmapCommand(const RoadmapCommandOptions& options, std::ostream& out) {
  requireSafeOutput("-o", options.output, {{"--scene", options.scene}});
  roadmap::RoadmapSettings settings;
  settings.allow_large = options.allow_large;
  if (options.vertices) {
    require(roadmap::checkVertexCount(static_cast<double>(*options.vertices), options.allow_large),
            "--vertices", kCommandLineLiftHint);
    settings.vertices = *options.vertices;
  }
  settings.seed = options.seed;
  settings.builder = roadmap::parseBuilder(options.builder);
  settings.threads = options.threads;

  const scenes::LoadedScene scene = scenes::LoadedScene::load(options.scene);
  const roadmap::ConfigurationChecker checker = scene.checker(options.group);
  const ContentHash hash = scenes::validityHash(scene.scene, options.group);
  const auto result = roadmap::buildRoadmap(checker, settings, hash, progressBars(options.quiet));

  RoadmapSummary summary = summarize(result.graph);
  summary.file_bytes = roadmap::saveRoadmap(options.output, result.info, result.graph);
  summary.group = options.group;
  summary.builder = std::string(roadmap::builderName(settings.builder));
  summary.threads = result.stats.threads;
  summary.seconds = result.stats.seconds;
  summary.output = options.output;
  out << summary.line() << '\n';
  return summary;
}

void addRoadmapCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("roadmap", "Build a PRM* roadmap of a group in a scene");
  struct Args {
    RoadmapCommandOptions options;
    double vertices = 0;  // checked as a number, so "-5" and "1e12" get the same clear words
  };
  auto args = std::make_shared<Args>();
  cmd->add_option("--scene", args->options.scene, "Scene YAML")->required();
  cmd->add_option("--group", args->options.group, "Planning group")->required();
  cmd->add_option("--vertices", args->vertices, "Milestones (default: per group, see README)");
  cmd->add_option("--seed", args->options.seed, "Random seed")
      ->check(wholeNumber())
      ->capture_default_str();
  cmd->add_option("--builder", args->options.builder, "parallel (TBB) or ompl (PRMstar)")
      ->check(CLI::IsMember({"parallel", "ompl"}))
      ->capture_default_str();
  addThreadsOption(*cmd, args->options.threads);
  addAllowLargeFlag(*cmd, args->options.allow_large);
  cmd->add_flag("--quiet", args->options.quiet, "No progress bar");
  cmd->add_option("-o,--output", args->options.output, "Roadmap file to write")->required();
  cmd->callback([args, cmd] {
    if (cmd->count("--vertices")) {
      require(roadmap::checkVertexCount(args->vertices, args->options.allow_large), "--vertices",
              kCommandLineLiftHint);
      args->options.vertices = static_cast<std::size_t>(args->vertices);
    }
    buildRoadmapCommand(args->options, std::cout);
  });
}

}  // namespace privmap::batch
