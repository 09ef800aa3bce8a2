#pragma once
// `privmap audit`: what the camera saw along trajectories, and with --roadmap/--labels which
// privacy weights each one is consistent with (privmap/audit/trajectory_audit.hpp;
// docs/audit.md).
//
//   privmap audit --scene S --group G --trajectory T.csv [--trajectory DIR ...]
//                 [--cameras wrist,head] [--roadmap R --labels L] [--epsilon 0.05] [--json]
//                 [-o DIR]
//
// A trajectory file is CSV with a header of the group's joint names (any order) and an
// optional `time` column, one waypoint a row (the --configs format); a folder stands for its
// *.csv files in name order. Prints one line per trajectory (JSON lines with --json); -o
// writes audit.csv, audit.jsonl and manifest.json into DIR whole.

#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "privmap/audit/trajectory_audit.hpp"
#include "privmap/kernels/visibility.hpp"

namespace privmap::batch {

struct AuditOptions {
  std::filesystem::path scene, roadmap, labels, output;  ///< roadmap, labels, output optional
  std::string group;  ///< required without a roadmap; with one, it must be the roadmap's
  std::vector<std::filesystem::path> trajectories;  ///< files and folders of files
  /// The camera model without labels (with labels, theirs), and the longest segment (unset:
  /// the default motion-check resolution).
  kernels::VisibilitySettings visibility;
  std::optional<double> resolution;
  /// Without labels, the cameras to look through (empty: the group's own); with labels, theirs.
  std::vector<std::string> cameras;
  AuditSettings settings;
  bool json = false, quiet = false;
  std::string command;  ///< for the manifest
};

/// Runs the audit; InputError (one line naming the file and field, nothing written) for bad
/// options, unreadable or malformed trajectories, a trajectory with fewer than 2 waypoints or a
/// roadmap or labels of another scene or group.
std::vector<TrajectoryAudit> auditCommand(const AuditOptions& options, std::ostream& out);

}  // namespace privmap::batch
