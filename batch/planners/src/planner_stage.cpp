#include "privmap/planners/planner_stage.hpp"

#include <optional>

#include "privmap/labels/label_rig.hpp"
#include "privmap/labels/label_settings.hpp"
#include "privmap/planners/planner_outputs.hpp"
#include "privmap/scenes/occluders.hpp"

namespace privmap::batch {

PlannerStudyResult runPlannerStage(const scenes::LoadedScene& scene,
                                   const roadmap::Roadmap& roadmap, const LabelFile& labels,
                                   const PlannerStudySettings& settings,
                                   const PlannerStudyOutput& output, const Progress& progress,
                                   const SweepInputNames& names) {
  requireValidPlannerStudySettings(settings);
  requireSweepInputsMatch(scene, roadmap, labels, names);
  std::optional<OutputFolder> folder;
  if (!output.folder.empty()) folder.emplace(output.folder, output.inputs_hash);

  const roadmap::ConfigurationChecker checker = scene.checker(roadmap.info.group);
  // Paths are measured through the labels' own cameras, with their model and with the cone.
  kernels::VisibilitySettings analytic;
  analytic.model = kernels::VisibilityModel::Analytic;
  analytic.occlusion = false;
  const LabelRig rig(scene, checker, labels.info.visibility, labels.info.cameras,
                     labels.info.resolution, names.labels + ": camera names");
  const LabelRig cone_rig(scene, checker, analytic, labels.info.cameras, labels.info.resolution,
                          names.labels + ": camera names");
  const EdgeLabeller& labeller = rig.labeller();
  const EdgeLabeller& cone = cone_rig.labeller();

  QueryOptions q;
  q.count = settings.queries;
  q.seed = settings.seed;
  q.threads = settings.threads;
  const std::vector<SweepQuery> queries =
      makeQueries(roadmap.graph, labeller, roadmap.info.resolution, q);
  progress.throwIfCancelled();

  const PlannerStudyInputs inputs{roadmap.graph,
                                  labels.labels,
                                  labeller,
                                  cone,
                                  labels.info.regions,
                                  roadmap.info.resolution,
                                  queries,
                                  describeVisibility(labels.info.visibility)};
  PlannerStudyResult result = runPlannerStudy(inputs, settings, progress);
  if (folder) {
    writePlannerStudyFiles(*folder, result);
    const nlohmann::json manifest{{"kind", "planners"},
                                  {"inputs_hash", output.inputs_hash.hex()},
                                  {"roadmap_checksum", roadmap.checksum.hex()},
                                  {"labels_checksum", labels.checksum.hex()}};
    folder->write("manifest.json", manifest.dump(2) + "\n");
    folder->commit();
  }
  return result;
}

}  // namespace privmap::batch
