#pragma once
// The audit as one call on a loaded scene, as `privmap audit` and the Python module both run
// it: which group and cameras measure the trajectories (a labelled roadmap's own, or the
// caller's), then the labeller and the audit itself.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "privmap/audit/trajectory_audit.hpp"
#include "privmap/foundation/setting_check.hpp"
#include "privmap/kernels/visibility.hpp"
#include "privmap/labels/label_file.hpp"
#include "privmap/roadmap/roadmap_file.hpp"
#include "privmap/scenes/loaded_scene.hpp"

namespace privmap::batch {

/// A labelled roadmap to audit against, loaded and checked against the scene
/// (requireSweepInputsMatch). `label` names the roadmap in errors.
struct AuditAgainst {
  const roadmap::Roadmap& roadmap;
  const LabelFile& labels;
  std::string label;
};

/// What the caller asks for; `group_field` names the group in errors ("--group", "group").
struct AuditRequest {
  std::string group;                       ///< empty: the roadmap's
  kernels::VisibilitySettings visibility;  ///< without a roadmap
  std::optional<double> resolution;        ///< without a roadmap; unset: kDefaultMotionResolution
  /// Without a roadmap, the cameras to look through (LabelRig's names; empty: the group's own).
  std::vector<std::string> cameras;
  std::string_view group_field = "--group";
  std::string_view resolution_field = "--resolution";
  std::string_view cameras_field = "--cameras";
};

/// How the trajectories are measured.
struct AuditMeasurement {
  std::string group;
  kernels::VisibilitySettings visibility;
  std::vector<std::string> cameras;  ///< as LabelRig takes them ("camera": the group's own)
  std::string cameras_field;         ///< names them in errors
  double resolution = 0.0;           ///< longest labelled segment
  double motion_resolution = 0.0;    ///< spacing of the validity check
};

/// With a labelled roadmap: its group (InputError when the request names another), its labels'
/// cameras, camera model and resolution (InputError when the request names cameras), its
/// motion-check resolution, so a trajectory along roadmap edges has its path's labels.
/// Without: the request's group (InputError when empty), cameras, camera model and resolution
/// (checked), and the default motion resolution.
AuditMeasurement auditMeasurement(const AuditRequest& request, const AuditAgainst* against);

/// The near-optimal margin: a finite number >= 0.
SettingCheck checkAuditEpsilon(double epsilon);

/// Audits the trajectories in `scene` as `measurement` says, looking through its cameras
/// (LabelRig: InputError naming the cameras field for an unknown one), against `against` when
/// given (auditTrajectories). The trajectories are the measurement group's.
std::vector<TrajectoryAudit> auditInScene(const scenes::LoadedScene& scene,
                                          const AuditMeasurement& measurement,
                                          const AuditAgainst* against,
                                          const std::vector<Trajectory>& trajectories,
                                          const AuditSettings& settings,
                                          const Progress& progress = {});

}  // namespace privmap::batch
