#include "privmap/cli/config_csv.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>

#include "privmap/foundation/input_error.hpp"
#include "privmap/foundation/number_range.hpp"

namespace privmap::batch {

namespace {

/// A cell without its surrounding blanks, and the 1-based column where its text starts.
struct Cell {
  std::string text;
  std::size_t column = 1;
};

std::vector<Cell> splitCells(const std::string& line) {
  std::vector<Cell> cells;
  std::size_t start = 0;
  while (true) {
    const std::size_t end = std::min(line.find(',', start), line.size());
    const std::string cell = line.substr(start, end - start);
    const auto b = cell.find_first_not_of(" \t\r");
    const auto e = cell.find_last_not_of(" \t\r");
    if (b == std::string::npos)
      cells.push_back({std::string(), start + 1});
    else
      cells.push_back({cell.substr(b, e - b + 1), start + b + 1});
    if (end == line.size()) break;
    start = end + 1;
  }
  return cells;
}

/// One cell's value: a finite number within the joint's bounds (the group's limits, which a
/// scene narrows to its workspace for the base; an unbounded joint has infinite ones).
double readValue(const Cell& cell, const std::string& line_where, const std::string& joint,
                 double lower, double upper) {
  const std::string where =
      line_where + ":" + std::to_string(cell.column) + ": column '" + joint + "': ";
  double value = 0.0;
  const char* first = cell.text.data();
  const char* last = first + cell.text.size();
  const auto [end, ec] = std::from_chars(first, last, value);
  if (ec != std::errc() || end != last || cell.text.empty())
    throw InputError(where + "'" + cell.text + "' is not a number");
  if (!std::isfinite(value)) throw InputError(where + cell.text + " is not a finite number");
  if (const std::string problem = rangeProblem(value, closedRange(lower, upper)); !problem.empty())
    throw InputError(where + "the value " + problem + " (the joint's bounds)");
  return value;
}

bool isBlank(const std::string& line) {
  return line.find_first_not_of(" \t\r") == std::string::npos;
}

/// The column of waypoint times in a trajectory file.
constexpr const char* kTimeColumn = "time";

TimedConfigurations readTable(const std::filesystem::path& file, const roadmap::RobotModel& robot,
                              const roadmap::PlanningGroup& group, bool allow_time) {
  const std::string name = file.string();
  std::ifstream in(file);
  if (!in)
    throw InputError(name + ": cannot read the " +
                     (allow_time ? "trajectory file" : "configuration file"));

  std::string line;
  std::size_t line_no = 0;
  while (std::getline(in, line) && (++line_no, isBlank(line) || line[0] == '#')) {
  }
  if (in.fail() && line_no == 0)
    throw InputError(name + ": empty file (expected a header of joint names)");
  std::vector<std::string> header;
  for (Cell& cell : splitCells(line)) header.push_back(std::move(cell.text));

  // column -> position in the group; the time column has none
  const std::size_t time_slot = group.dimension();
  std::vector<std::size_t> slot(header.size());
  bool timed = false;
  std::vector<bool> seen(group.dimension(), false);
  for (std::size_t c = 0; c < header.size(); ++c) {
    if (allow_time && header[c] == kTimeColumn) {
      if (timed)
        throw InputError(name + ":" + std::to_string(line_no) + ": header: column '" + kTimeColumn +
                         "' appears twice");
      timed = true;
      slot[c] = time_slot;
      continue;
    }
    std::size_t k = 0;
    while (k < group.dimension() && robot.variables()[group.variables[k]].name != header[c]) ++k;
    if (k == group.dimension())
      throw InputError(name + ":" + std::to_string(line_no) + ": header: '" + header[c] +
                       "' is not a joint of group '" + group.name + "'");
    if (seen[k])
      throw InputError(name + ":" + std::to_string(line_no) + ": header: joint '" + header[c] +
                       "' appears twice");
    seen[k] = true;
    slot[c] = k;
  }
  for (std::size_t k = 0; k < group.dimension(); ++k)
    if (!seen[k])
      throw InputError(name + ":" + std::to_string(line_no) + ": header: joint '" +
                       robot.variables()[group.variables[k]].name + "' of group '" + group.name +
                       "' is missing");

  TimedConfigurations table;
  while (std::getline(in, line)) {
    ++line_no;
    if (isBlank(line) || line[0] == '#') continue;
    const std::vector<Cell> cells = splitCells(line);
    const std::string where = name + ":" + std::to_string(line_no);
    if (cells.size() != header.size())
      throw InputError(where + ": expected " + std::to_string(header.size()) + " values, found " +
                       std::to_string(cells.size()));
    std::vector<double> row(group.dimension());
    for (std::size_t c = 0; c < cells.size(); ++c) {
      if (slot[c] == time_slot) {
        const double t = readValue(cells[c], where, header[c], -INFINITY, INFINITY);
        if (!table.times.empty() && t < table.times.back())
          throw InputError(where + ":" + std::to_string(cells[c].column) + ": column '" +
                           kTimeColumn + "': " + cells[c].text +
                           " is earlier than the waypoint before (times must not decrease)");
        table.times.push_back(t);
        continue;
      }
      const auto k = static_cast<Eigen::Index>(slot[c]);
      row[slot[c]] = readValue(cells[c], where, header[c], group.lower[k], group.upper[k]);
    }
    table.rows.push_back(std::move(row));
  }
  return table;
}

}  // namespace

std::vector<std::vector<double>> readConfigurations(const std::filesystem::path& file,
                                                    const roadmap::RobotModel& robot,
                                                    const roadmap::PlanningGroup& group) {
  return readTable(file, robot, group, /*allow_time=*/false).rows;
}

TimedConfigurations readTimedConfigurations(const std::filesystem::path& file,
                                            const roadmap::RobotModel& robot,
                                            const roadmap::PlanningGroup& group) {
  return readTable(file, robot, group, /*allow_time=*/true);
}

}  // namespace privmap::batch
