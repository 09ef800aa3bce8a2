#pragma once
// Configuration files: CSV with a header naming a group's joints, one configuration a row.

#include <filesystem>
#include <vector>

#include "privmap/roadmap/robot_model.hpp"

namespace privmap::batch {

/// Rows of group values, in the group's joint order (columns may come in any order).
/// Throws InputError naming the file and line for a missing, unknown or repeated joint or a
/// wrong number of values, and "<file>:<line>:<column>: column '<joint>': …" for a value that
/// is not a number, a NaN/infinity, or one outside the group's bounds (group.lower/upper: the
/// joint limits, narrowed by a scene's workspace; an unbounded joint takes any finite value).
std::vector<std::vector<double>> readConfigurations(const std::filesystem::path& file,
                                                    const roadmap::RobotModel& robot,
                                                    const roadmap::PlanningGroup& group);

/// A trajectory file: configurations as above, and optionally a `time` column.
struct TimedConfigurations {
  std::vector<std::vector<double>> rows;
  std::vector<double> times;  ///< one per row, or empty when the file has no `time` column
};

/// readConfigurations, also accepting a `time` column (finite numbers, non-decreasing down the
/// file: "<file>:<line>:<column>: column 'time': ..." otherwise).
TimedConfigurations readTimedConfigurations(const std::filesystem::path& file,
                                            const roadmap::RobotModel& robot,
                                            const roadmap::PlanningGroup& group);

}  // namespace privmap::batch
