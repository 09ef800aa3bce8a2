#pragma once
// Small conversions from Eigen to JSON used by every JSON-lines command.

#include <nlohmann/json.hpp>

#include <Eigen/Geometry>

namespace privmap::batch {

nlohmann::json toJson(const Eigen::Vector3d& v);
nlohmann::json toJsonWxyz(const Eigen::Quaterniond& q);
/// {"xyz": [...], "quat_wxyz": [...]}
nlohmann::json poseJson(const Eigen::Isometry3d& pose);

}  // namespace privmap::batch
