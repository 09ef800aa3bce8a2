// audit(): any trajectory's privacy, and against a labelled roadmap the weights it fits
// (docs/audit.md). The trajectory comes as an array, so its checks are this file's: the
// command line reads and checks a CSV file the same way (finite values within the bounds).

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cmath>
#include <optional>

#include "bindings.hpp"
#include "handles.hpp"
#include "interruptible_call.hpp"
#include "json_objects.hpp"
#include "privmap/audit/audit_outputs.hpp"
#include "privmap/audit/audit_stage.hpp"
#include "privmap/foundation/input_error.hpp"
#include "privmap/foundation/number_range.hpp"
#include "privmap/foundation/text_format.hpp"
#include "privmap/labels/label_settings.hpp"

namespace py = pybind11;

namespace privmap::python {

using namespace privmap::batch;  // this file binds the labels layer

namespace {

using Waypoints = py::array_t<double, py::array::c_style | py::array::forcecast>;

/// The waypoints as a Trajectory: k x d with k >= 2, each value finite and within its joint's
/// bounds; `times` empty or one per waypoint, finite and non-decreasing.
Trajectory trajectoryOf(const Waypoints& waypoints, const std::optional<Waypoints>& times,
                        const roadmap::ConfigurationChecker& checker, const std::string& name) {
  const roadmap::PlanningGroup& group = checker.group();
  if (waypoints.ndim() != 2 || static_cast<std::size_t>(waypoints.shape(1)) != group.dimension())
    throw InputError(name + ": expected a k x " + std::to_string(group.dimension()) + " array of " +
                     group.name + " configurations");
  const std::size_t rows = static_cast<std::size_t>(waypoints.shape(0));
  if (rows < 2)
    throw InputError(name + ": a trajectory needs at least 2 waypoints, found " +
                     std::to_string(rows));
  Trajectory t{name, {}, {}};
  const auto w = waypoints.unchecked<2>();
  for (std::size_t i = 0; i < rows; ++i) {
    std::vector<double> q(group.dimension());
    for (std::size_t j = 0; j < q.size(); ++j) {
      q[j] = w(i, j);
      const std::string& joint = checker.robot().variables()[group.variables[j]].name;
      const std::string where =
          name + ": waypoint " + std::to_string(i) + ": joint '" + joint + "': ";
      if (!std::isfinite(q[j]))
        throw InputError(where + numberText(q[j]) + " is not a finite number");
      if (const std::string problem =
              rangeProblem(q[j], closedRange(group.lower[j], group.upper[j]));
          !problem.empty())
        throw InputError(where + "the value " + problem + " (the joint's bounds)");
    }
    t.waypoints.push_back(std::move(q));
  }
  if (times) {
    if (times->ndim() != 1 || static_cast<std::size_t>(times->shape(0)) != rows)
      throw InputError(name + ": times: expected one time per waypoint (" + std::to_string(rows) +
                       ")");
    const auto s = times->unchecked<1>();
    for (std::size_t i = 0; i < rows; ++i) {
      if (!std::isfinite(s(i)) || (i && s(i) < s(i - 1)))
        throw InputError(name + ": times: waypoint " + std::to_string(i) +
                         ": times must be finite and non-decreasing, found " + numberText(s(i)));
      t.times.push_back(s(i));
    }
  }
  return t;
}

py::object audit(const SceneHandle& scene, const Waypoints& waypoints,
                 std::optional<std::string> group, std::optional<Waypoints> times,
                 std::optional<RoadmapHandle> roadmap, std::optional<LabelsHandle> labels,
                 double epsilon, const std::string& model, bool occlusion, double rays,
                 std::optional<double> resolution, std::size_t threads, const std::string& name,
                 const py::object& progress) {
  require(checkAuditEpsilon(epsilon), "epsilon", {});
  if (roadmap.has_value() != labels.has_value())
    throw InputError(roadmap ? "roadmap: needs its labels (labels=)"
                             : "labels: needs the roadmap it labels (roadmap=)");
  std::optional<AuditAgainst> against;
  if (roadmap) {
    requireSweepInputsMatch(*scene.scene, *roadmap->roadmap, *labels->file,
                            inputNames(scene, *roadmap, *labels));
    against.emplace(AuditAgainst{*roadmap->roadmap, *labels->file, roadmap->label});
  }
  AuditRequest request;
  request.group = group.value_or("");
  request.visibility = visibilitySettings(model, occlusion ? "on" : "off", rays, false);
  request.resolution = resolution;
  request.group_field = "group";
  request.resolution_field = "resolution";
  const AuditMeasurement measurement = auditMeasurement(request, against ? &*against : nullptr);

  const scenes::LoadedScene& loaded = *scene.scene;
  const std::vector<Trajectory> trajectories{
      trajectoryOf(waypoints, times, loaded.checker(measurement.group), name)};
  AuditSettings settings;
  settings.epsilon = epsilon;
  settings.threads = threads;
  const std::vector<TrajectoryAudit> audits = callInterruptibly(
      [&](const Progress& p) {
        return auditInScene(loaded, measurement, against ? &*against : nullptr, trajectories,
                            settings, p);
      },
      progress);
  std::vector<std::string> regions;
  for (const auto& r : loaded.scene.regions) regions.push_back(r.name);
  py::object result = toPython(batch::auditJson(audits.front(), regions, measurement.cameras));
  result["summary"] = batch::describeAudit(audits.front(), regions);
  return result;
}

}  // namespace

void bindAudit(py::module_& m) {
  m.def("audit", &audit, py::arg("scene"), py::arg("waypoints"), py::kw_only(),
        py::arg("group") = py::none(), py::arg("times") = py::none(),
        py::arg("roadmap") = py::none(), py::arg("labels") = py::none(), py::arg("epsilon") = 0.05,
        py::arg("model") = "rays", py::arg("occlusion") = true,
        py::arg("rays") = static_cast<double>(kernels::kDefaultRayCount),
        py::arg("resolution") = py::none(), py::arg("threads") = 0, py::arg("name") = "trajectory",
        py::arg("progress") = py::none(),
        "Audits one trajectory (k x d waypoints of `group`, optionally timed) as `privmap "
        "audit` does: its length, violation, exposure and who is in view when; with a labelled "
        "roadmap (roadmap=, labels=: their camera model and resolution are used) also the "
        "weights it is consistent with, a verdict, each person's own fit and the person it seems "
        "to target. Returns the audit.jsonl record as a dict, "
        "plus 'summary' (the CLI's line).");
}

}  // namespace privmap::python
