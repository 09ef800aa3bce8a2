#pragma once
// Configuration files: CSV with a header naming a group's joints, one configuration a row.

#include <filesystem>
#include <vector>

#include "privmap/roadmap/robot_model.hpp"

namespace privmap::batch {

/// Rows of group values, in the group's joint order (columns may come in any order).
/// Throws InputError naming the file, line and column for a missing, unknown or repeated joint,
/// a wrong number of values, a value that is not a number, or a NaN/infinity.
std::vector<std::vector<double>> readConfigurations(const std::filesystem::path& file,
                                                    const roadmap::RobotModel& robot,
                                                    const roadmap::PlanningGroup& group);

}  // namespace privmap::batch
