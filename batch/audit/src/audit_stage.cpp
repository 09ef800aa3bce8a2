#include "privmap/audit/audit_stage.hpp"

#include <cmath>

#include "privmap/foundation/input_error.hpp"
#include "privmap/foundation/text_format.hpp"
#include "privmap/labels/label_settings.hpp"
#include "privmap/roadmap/motion_validation.hpp"
#include "privmap/scenes/occluders.hpp"

namespace privmap::batch {

AuditMeasurement auditMeasurement(const AuditRequest& request, const AuditAgainst* against) {
  const std::string field(request.group_field);
  AuditMeasurement m;
  if (against) {
    const std::string& built = against->roadmap.info.group;
    if (!request.group.empty() && request.group != built)
      throw InputError(field + ": '" + request.group + "' is not the group of " + against->label +
                       " ('" + built + "')");
    m.group = built;
    m.visibility = against->labels.info.visibility;
    m.resolution = against->labels.info.resolution;
    m.motion_resolution = against->roadmap.info.resolution;
    return m;
  }
  if (request.group.empty())
    throw InputError(field + ": required without a roadmap (which group the trajectories move)");
  m.group = request.group;
  m.visibility = request.visibility;
  m.resolution = request.resolution.value_or(roadmap::kDefaultMotionResolution);
  require(checkResolution(m.resolution), request.resolution_field, {});
  m.motion_resolution = roadmap::kDefaultMotionResolution;
  return m;
}

SettingCheck checkAuditEpsilon(double epsilon) {
  if (std::isfinite(epsilon) && epsilon >= 0.0) return std::nullopt;
  return SettingProblem{
      "must be a finite number >= 0 (the near-optimal margin), found " + numberText(epsilon),
      false};
}

std::vector<TrajectoryAudit> auditInScene(const scenes::LoadedScene& scene,
                                          const AuditMeasurement& m, const AuditAgainst* against,
                                          const std::vector<Trajectory>& trajectories,
                                          const AuditSettings& settings, const Progress& progress) {
  const roadmap::ConfigurationChecker checker = scene.checker(m.group);
  const kernels::VisibilityKernel kernel =
      scenes::visibilityKernel(scene.scene, scene.device, m.visibility);
  const EdgeLabeller labeller(checker, kernel, m.resolution);
  if (against)
    return auditTrajectories(labeller,
                             {against->roadmap.graph, against->labels.labels, m.motion_resolution},
                             trajectories, settings, progress);
  return auditTrajectories(labeller, m.motion_resolution, trajectories, settings, progress);
}

}  // namespace privmap::batch
