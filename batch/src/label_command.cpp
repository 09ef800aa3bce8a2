#include "privmap/batch/label_command.hpp"

#include <sstream>

#include "privmap/batch/loaded_scene.hpp"
#include "privmap/batch/roadmap_io.hpp"
#include "privmap/batch/text_format.hpp"
#include "privmap/roadmap/input_error.hpp"
#include "privmap/scenes/occluders.hpp"
#include "privmap/scenes/scene_hash.hpp"

namespace privmap::batch {

namespace {

double percent(double part, double whole) { return whole > 0.0 ? 100.0 * part / whole : 0.0; }

}  // namespace

kernels::VisibilitySettings visibilitySettings(const std::string& model,
                                               const std::string& occlusion, std::size_t rays) {
  kernels::VisibilitySettings s;
  if (model == "rays")
    s.model = kernels::VisibilityModel::Rays;
  else if (model == "analytic")
    s.model = kernels::VisibilityModel::Analytic;
  else
    throw InputError("--model: unknown model '" + model + "' (expected rays or analytic)");
  if (occlusion != "on" && occlusion != "off")
    throw InputError("--occlusion: expected on or off, found '" + occlusion + "'");
  s.occlusion = occlusion == "on";
  if (rays == 0) throw InputError("--rays: the bundle needs at least 1 ray");
  s.rays = rays;
  return s;
}

std::string describeVisibility(const kernels::VisibilitySettings& s) {
  if (s.model == kernels::VisibilityModel::Analytic) return "analytic";
  return "rays " + std::to_string(s.rays) + ", occlusion " + (s.occlusion ? "on" : "off");
}

std::string LabelSummary::line() const {
  std::ostringstream s;
  const auto& t = stats;
  s << "labels: " << t.edges << " edges, " << t.segments << " segments, "
    << fixed(static_cast<double>(t.rays_traced) / 1e6, 2) << " M rays traced, "
    << fixed(percent(static_cast<double>(t.segments_traced), static_cast<double>(t.segments)), 1)
    << "% of segments needed rays, " << fixed(percent(t.violating_length, t.total_length), 2)
    << "% of roadmap length violating, " << fixed(t.seconds, 1) << " s (" << model << ", "
    << t.threads << (t.threads == 1 ? " thread" : " threads") << "), "
    << fixed(t.edges ? static_cast<double>(file_bytes) / static_cast<double>(t.edges) : 0.0, 1)
    << " bytes/edge";
  if (!output.empty()) s << " -> " << output.string();
  return s.str();
}

LabelSummary labelCommand(const LabelCommandOptions& options, std::ostream& out) {
  const LoadedScene scene = LoadedScene::load(options.scene);
  const roadmap::Roadmap r = loadRoadmap(options.roadmap);
  roadmap::requireRoadmapMatches(r, options.roadmap.string(),
                                 scenes::validityHash(scene.scene, r.info.group),
                                 options.scene.string(), r.info.group);
  const double resolution = options.resolution.value_or(r.info.resolution);
  if (!(resolution > 0.0))
    throw InputError("--resolution: must be positive, found " + std::to_string(resolution));

  const roadmap::ConfigurationChecker checker = scene.checker(r.info.group);
  const kernels::VisibilityKernel kernel =
      scenes::visibilityKernel(scene.scene, scene.device, options.visibility);
  const EdgeLabeller labeller(checker, kernel, resolution);

  LabelSummary summary;
  EdgeLabels labels;
  {
    ProgressBar bar("label " + r.info.group, r.graph.edgeCount(), options.quiet);
    labels = labelRoadmap(r.graph, labeller, options.threads, &bar, &summary.stats);
  }

  LabelInfo info;
  info.roadmap_checksum = r.checksum;
  info.visibility_hash = scenes::visibilityHash(scene.scene, options.visibility);
  info.visibility = options.visibility;
  info.resolution = resolution;
  for (const auto& region : scene.scene.regions) info.regions.push_back(region.name);
  summary.file_bytes = saveLabels(options.output, info, labels);
  summary.model = describeVisibility(options.visibility);
  summary.output = options.output;
  out << summary.line() << '\n';
  return summary;
}

}  // namespace privmap::batch
