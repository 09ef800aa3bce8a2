#include "privmap/labels/label_stage.hpp"

#include <sstream>

#include "privmap/foundation/input_error.hpp"
#include "privmap/foundation/text_format.hpp"
#include "privmap/labels/label_rig.hpp"
#include "privmap/scenes/occluders.hpp"
#include "privmap/scenes/scene_hash.hpp"

namespace privmap::batch {

namespace {

double percent(double part, double whole) { return whole > 0.0 ? 100.0 * part / whole : 0.0; }

}  // namespace

LabelResult computeLabels(const scenes::LoadedScene& scene, const roadmap::Roadmap& roadmap,
                          const LabelSettings& settings, const Progress& progress,
                          const std::string& scene_label, const std::string& roadmap_label) {
  const std::string& group = roadmap.info.group;
  roadmap::requireRoadmapMatches(roadmap, roadmap_label, scenes::validityHash(scene.scene, group),
                                 scene_label, group);
  const double resolution = settings.resolution.value_or(roadmap.info.resolution);
  constexpr std::string_view lift = "set LabelSettings::allow_large to label it anyway";
  if (settings.visibility.model == kernels::VisibilityModel::Rays)
    require(checkRayCount(static_cast<double>(settings.visibility.rays), settings.allow_large),
            "rays", lift);
  require(checkSegmentCount(roadmap.graph, resolution, settings.allow_large), "resolution", lift);

  const roadmap::ConfigurationChecker checker = scene.checker(group);
  const LabelRig rig(scene, checker, settings.visibility, settings.cameras, resolution);

  LabelResult result;
  progress.start("label " + group, roadmap.graph.edgeCount());
  result.labels =
      labelRoadmap(roadmap.graph, rig.labeller(), settings.threads, progress, &result.stats);
  progress.finish();

  result.info.roadmap_checksum = roadmap.checksum;
  result.info.visibility_hash = rig.visibilityHash();
  result.info.visibility = settings.visibility;
  result.info.resolution = resolution;
  result.info.cameras = rig.cameraNames();
  for (const auto& region : scene.scene.regions) result.info.regions.push_back(region.name);
  return result;
}

std::string describeLabelling(const LabelStats& t, const kernels::VisibilitySettings& visibility,
                              std::size_t file_bytes) {
  std::ostringstream s;
  s << t.edges << " edges, " << t.segments << " segments, "
    << fixed(static_cast<double>(t.rays_traced) / 1e6, 2) << " M rays traced, "
    << fixed(percent(static_cast<double>(t.segments_traced), static_cast<double>(t.segments)), 1)
    << "% of segments needed rays, " << fixed(percent(t.violating_length, t.total_length), 2)
    << "% of roadmap length violating, " << fixed(t.seconds, 1) << " s ("
    << describeVisibility(visibility) << ", " << t.threads
    << (t.threads == 1 ? " thread" : " threads") << "), "
    << fixed(t.edges ? static_cast<double>(file_bytes) / static_cast<double>(t.edges) : 0.0, 1)
    << " bytes/edge";
  return s.str();
}

}  // namespace privmap::batch
