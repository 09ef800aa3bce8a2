#pragma once
// Small conversions from Eigen to JSON used by every JSON-lines command.

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>
#include <ostream>
#include <vector>

#include "privmap/roadmap/robot_model.hpp"

namespace privmap::batch {

nlohmann::json toJson(const Eigen::Vector3d& v);
nlohmann::json toJsonWxyz(const Eigen::Quaterniond& q);
/// {"xyz": [...], "quat_wxyz": [...]}
nlohmann::json poseJson(const Eigen::Isometry3d& pose);

struct GroupRows;

/// {"link", "xyz", "quat_wxyz", "axis"} of the group's camera.
nlohmann::json cameraJson(const GroupRows& rows, const roadmap::CameraPose& camera);

/// Writes one compact JSON document per line, all at once (the output is built first, so a
/// command that throws while building it prints nothing).
void writeJsonLines(const std::vector<nlohmann::json>& lines, std::ostream& out);

}  // namespace privmap::batch
