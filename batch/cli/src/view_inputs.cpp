#include "privmap/cli/view_inputs.hpp"

#include "privmap/foundation/input_error.hpp"
#include "privmap/foundation/output_path.hpp"
#include "privmap/scenes/occluders.hpp"
#include "privmap/scenes/scene_hash.hpp"
#include "privmap/sweep/sweep_stage.hpp"
#include "privmap/view/sweep_paths.hpp"

namespace privmap::batch {

LoadedView loadView(const ViewInputs& in) {
  if (!in.paths.empty() && in.roadmap.empty())
    throw InputError("--paths: needs --roadmap (the roadmap the sweep ran on)");
  if (!in.labels.empty() && in.roadmap.empty())
    throw InputError("--labels: needs --roadmap (the roadmap they label)");
  if (!in.path_ids.empty() && in.paths.empty())
    throw InputError("--path: needs --paths (the sweep folder that saved the paths)");
  LoadedView v{scenes::LoadedScene::load(in.scene), {}, {}, {}, {}};
  std::string group = in.group;
  if (!in.roadmap.empty()) {
    v.roadmap = roadmap::loadRoadmap(in.roadmap);
    if (group.empty()) group = v.roadmap->info.group;
    roadmap::requireRoadmapMatches(*v.roadmap, in.roadmap.string(),
                                   scenes::validityHash(v.scene.scene, group), in.scene.string(),
                                   group);
  }
  if (group.empty()) {
    if (v.scene.scene.groups.empty())
      throw InputError(in.scene.string() + ": groups: the scene sets up no planning group");
    group = v.scene.scene.groups.front();
  }
  kernels::VisibilitySettings visibility;
  double resolution = v.roadmap ? v.roadmap->info.resolution : 0.05;
  if (!in.labels.empty()) {
    v.labels = loadLabels(in.labels);
    requireSweepInputsMatch(v.scene, *v.roadmap, *v.labels,
                            {in.scene.string(), in.roadmap.string(), in.labels.string()});
    visibility = v.labels->info.visibility;
    resolution = v.labels->info.resolution;
  }
  v.view = view::viewScene(v.scene, group);
  if (in.paths.empty()) return v;
  const std::vector<view::ViewPath> paths =
      view::loadSweepPaths(in.paths, *v.roadmap, in.roadmap.string(), in.path_ids);
  const roadmap::ConfigurationChecker checker = v.scene.checker(group);
  const kernels::VisibilityKernel kernel =
      scenes::visibilityKernel(v.scene.scene, v.scene.device, visibility);
  const EdgeLabeller labeller(checker, kernel, resolution);
  for (const view::ViewPath& p : paths) v.tracks.push_back(view::trackPath(labeller, p));
  return v;
}

void requireSafeViewOutput(const std::filesystem::path& output, const ViewInputs& in) {
  requireSafeOutput("-o", output,
                    {{"--scene", in.scene},
                     {"--roadmap", in.roadmap},
                     {"--labels", in.labels},
                     {"--paths", in.paths}});
}

}  // namespace privmap::batch
