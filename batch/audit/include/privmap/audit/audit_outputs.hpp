#pragma once
// The tables of an audit (columns documented in docs/audit.md): audit.csv, one row per
// trajectory, and audit.jsonl, one JSON document per trajectory with its view intervals.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "privmap/audit/trajectory_audit.hpp"

namespace privmap::batch {

/// audit.csv: trajectory, waypoints, valid, invalid_waypoint, invalid_motion, length,
/// violation, violation_fraction, exposure, duration, violating_time; with a roadmap: solved,
/// agnostic_length, agnostic_violation_fraction, length_ratio, hull_vertices, front_paths,
/// least_violation, excess_violation, verdict, best_weight, best_gap, agnostic_gap and the
/// optimal and near-optimal weight intervals (from/to per side); then seen_<region> and, when
/// timed, seen_time_<region>; per camera violation_by_<camera> and seen_<region>_by_<camera>;
/// with a roadmap suspected_target and per region its own fit: seen_fraction_, verdict_,
/// best_weight_, best_gap_ and the near-optimal intervals near_{preserving,violating}_{from,to}_
/// <region>. A value that does not exist is an empty field.
std::string auditCsv(const std::vector<TrajectoryAudit>& audits,
                     const std::vector<std::string>& regions,
                     const std::vector<std::string>& cameras, bool with_roadmap);

/// One trajectory's audit as JSON: the same fields, per region its view intervals, per camera
/// what it saw, and with a roadmap per person its own fit and the suspected target.
nlohmann::json auditJson(const TrajectoryAudit& audit, const std::vector<std::string>& regions,
                         const std::vector<std::string>& cameras);

}  // namespace privmap::batch
