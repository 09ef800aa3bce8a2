#include "privmap/cli/json_output.hpp"

#include <sstream>

#include "privmap/cli/group_rows.hpp"

namespace privmap::batch {

nlohmann::json toJson(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

nlohmann::json toJsonWxyz(const Eigen::Quaterniond& q) {
  // One sign convention (w >= 0) so equal rotations print equal.
  const Eigen::Quaterniond c = q.w() < 0 ? Eigen::Quaterniond(-q.coeffs()) : q;
  return {c.w(), c.x(), c.y(), c.z()};
}

nlohmann::json cameraJson(const GroupRows& rows, const roadmap::CameraPose& camera) {
  const auto& robot = *rows.loaded.scene.robot;
  return {{"link", robot.linkNames()[rows.checker.group().camera.link]},
          {"xyz", toJson(camera.position)},
          {"quat_wxyz", toJsonWxyz(camera.orientation)},
          {"axis", toJson(camera.axis)}};
}

nlohmann::json poseJson(const Eigen::Isometry3d& pose) {
  return {{"xyz", toJson(pose.translation())},
          {"quat_wxyz", toJsonWxyz(Eigen::Quaterniond(pose.rotation()))}};
}

void writeJsonLines(const std::vector<nlohmann::json>& lines, std::ostream& out) {
  std::ostringstream text;
  for (const auto& line : lines) text << line.dump() << '\n';
  out << text.str() << std::flush;
}

}  // namespace privmap::batch
