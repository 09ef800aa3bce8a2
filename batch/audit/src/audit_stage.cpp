#include "privmap/audit/audit_stage.hpp"

#include <cmath>

#include "privmap/foundation/input_error.hpp"
#include "privmap/foundation/text_format.hpp"
#include "privmap/labels/label_rig.hpp"
#include "privmap/labels/label_settings.hpp"
#include "privmap/roadmap/motion_validation.hpp"

namespace privmap::batch {

namespace {

std::string joined(const std::vector<std::string>& names) {
  std::string s;
  for (const std::string& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

}  // namespace

AuditMeasurement auditMeasurement(const AuditRequest& request, const AuditAgainst* against) {
  const std::string field(request.group_field);
  AuditMeasurement m;
  if (against) {
    const std::string& built = against->roadmap.info.group;
    if (!request.group.empty() && request.group != built)
      throw InputError(field + ": '" + request.group + "' is not the group of " + against->label +
                       " ('" + built + "')");
    if (!request.cameras.empty())
      throw InputError(std::string(request.cameras_field) + ": with labels their own cameras (" +
                       joined(against->labels.info.cameras) + ") are used; leave it out");
    m.group = built;
    m.visibility = against->labels.info.visibility;
    m.cameras = against->labels.info.cameras;
    m.cameras_field = against->label + ": cameras";
    m.resolution = against->labels.info.resolution;
    m.motion_resolution = against->roadmap.info.resolution;
    return m;
  }
  if (request.group.empty())
    throw InputError(field + ": required without a roadmap (which group the trajectories move)");
  m.group = request.group;
  m.visibility = request.visibility;
  m.cameras = request.cameras.empty() ? std::vector<std::string>{"camera"} : request.cameras;
  m.cameras_field = request.cameras_field;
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
  // The labels' cameras with a roadmap, so connections and trajectories are labelled as its
  // edges were.
  const LabelRig rig(scene, checker, m.visibility, m.cameras, m.resolution, m.cameras_field);
  const EdgeLabeller& labeller = rig.labeller();
  if (against)
    return auditTrajectories(labeller,
                             {against->roadmap.graph, against->labels.labels, m.motion_resolution},
                             trajectories, settings, progress);
  return auditTrajectories(labeller, m.motion_resolution, trajectories, settings, progress);
}

}  // namespace privmap::batch
