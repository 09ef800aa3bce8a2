#include "privmap/cli/config_csv.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

#include "privmap/foundation/input_error.hpp"

namespace privmap::batch {

namespace {

std::vector<std::string> splitCells(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) {
    const auto b = cell.find_first_not_of(" \t\r");
    const auto e = cell.find_last_not_of(" \t\r");
    cells.push_back(b == std::string::npos ? std::string() : cell.substr(b, e - b + 1));
  }
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

bool isBlank(const std::string& line) {
  return line.find_first_not_of(" \t\r") == std::string::npos;
}

}  // namespace

std::vector<std::vector<double>> readConfigurations(const std::filesystem::path& file,
                                                    const roadmap::RobotModel& robot,
                                                    const roadmap::PlanningGroup& group) {
  const std::string name = file.string();
  std::ifstream in(file);
  if (!in) throw InputError(name + ": cannot read the configuration file");

  std::string line;
  std::size_t line_no = 0;
  while (std::getline(in, line) && (++line_no, isBlank(line) || line[0] == '#')) {
  }
  if (in.fail() && line_no == 0)
    throw InputError(name + ": empty file (expected a header of joint names)");
  const std::vector<std::string> header = splitCells(line);

  // column -> position in the group
  std::vector<std::size_t> slot(header.size());
  std::vector<bool> seen(group.dimension(), false);
  for (std::size_t c = 0; c < header.size(); ++c) {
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

  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    ++line_no;
    if (isBlank(line) || line[0] == '#') continue;
    const std::vector<std::string> cells = splitCells(line);
    const std::string where = name + ":" + std::to_string(line_no);
    if (cells.size() != header.size())
      throw InputError(where + ": expected " + std::to_string(header.size()) + " values, found " +
                       std::to_string(cells.size()));
    std::vector<double> row(group.dimension());
    for (std::size_t c = 0; c < cells.size(); ++c) {
      double value = 0.0;
      const char* first = cells[c].data();
      const char* last = first + cells[c].size();
      const auto [end, ec] = std::from_chars(first, last, value);
      if (ec != std::errc() || end != last || cells[c].empty())
        throw InputError(where + ": column '" + header[c] + "': '" + cells[c] +
                         "' is not a number");
      if (!std::isfinite(value))
        throw InputError(where + ": column '" + header[c] + "': " + cells[c] +
                         " is not a finite number");
      row[slot[c]] = value;
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

}  // namespace privmap::batch
