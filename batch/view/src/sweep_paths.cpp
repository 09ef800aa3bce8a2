#include "privmap/view/sweep_paths.hpp"

#include <charconv>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>

#include "privmap/foundation/input_error.hpp"
#include "privmap/foundation/text_format.hpp"

namespace privmap::view {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

struct PathId {
  std::size_t query = 0;
  std::optional<double> weight;  ///< none: every weight
};

PathId parseId(const std::string& id) {
  const auto colon = id.find(':');
  const std::string q = id.substr(0, colon);
  PathId out;
  const auto [end, error] = std::from_chars(q.data(), q.data() + q.size(), out.query);
  bool ok = error == std::errc() && end == q.data() + q.size() && !q.empty();
  if (ok && colon != std::string::npos) {
    const std::string w = id.substr(colon + 1);
    double value = 0.0;
    const auto [wend, werror] = std::from_chars(w.data(), w.data() + w.size(), value);
    ok = werror == std::errc() && wend == w.data() + w.size() && !w.empty();
    out.weight = value;
  }
  if (!ok)
    throw InputError("--path: '" + id + "' is not a path id (expected Q:W, e.g. 3:-5, or Q)");
  return out;
}

void requireSameRoadmap(const fs::path& folder, const roadmap::Roadmap& roadmap,
                        const std::string& roadmap_label) {
  const fs::path file = folder / "manifest.json";
  std::ifstream in(file);
  const json m = in ? json::parse(in, nullptr, false) : json();
  const json* checksum = nullptr;
  if (m.is_object() && m.contains("inputs") && m["inputs"].is_object() &&
      m["inputs"].contains("roadmap") && m["inputs"]["roadmap"].is_object() &&
      m["inputs"]["roadmap"].contains("checksum"))
    checksum = &m["inputs"]["roadmap"]["checksum"];
  if (!checksum || !checksum->is_string())
    throw InputError(file.string() +
                     ": inputs.roadmap.checksum: missing (not the manifest of a sweep folder)");
  if (checksum->get<std::string>() != roadmap.checksum.hex())
    throw InputError(file.string() + ": inputs.roadmap.checksum: the paths are of roadmap " +
                     checksum->get<std::string>() + ", not of " + roadmap_label + " (" +
                     roadmap.checksum.hex() + ")");
}

struct SavedPath {
  std::size_t query = 0;
  double weight = 0.0;
  std::vector<std::vector<double>> configurations;
};

std::vector<SavedPath> readPaths(const fs::path& file, std::size_t dimension) {
  std::ifstream in(file);
  if (!in)
    throw InputError(file.string() +
                     ": cannot read (a sweep writes it with --save-paths; privmap run's sweeps "
                     "do not)");
  std::vector<SavedPath> paths;
  std::size_t number = 0;
  for (std::string line; std::getline(in, line);) {
    ++number;
    if (line.empty()) continue;
    const std::string where = file.string() + ":" + std::to_string(number) + ": ";
    const json j = json::parse(line, nullptr, false);
    if (!j.is_object() || !j.contains("query") || !j["query"].is_number_unsigned())
      throw InputError(where + "query: missing or not a whole number");
    if (!j.contains("weight") || !j["weight"].is_number())
      throw InputError(where + "weight: missing or not a number");
    if (!j.contains("configurations") || !j["configurations"].is_array() ||
        j["configurations"].empty())
      throw InputError(where + "configurations: missing or empty");
    SavedPath p{j["query"].get<std::size_t>(), j["weight"].get<double>(), {}};
    for (const json& q : j["configurations"]) {
      if (!q.is_array() || q.size() != dimension)
        throw InputError(where + "configurations: expected " + std::to_string(dimension) +
                         " values per configuration");
      std::vector<double> values;
      for (const json& v : q) {
        if (!v.is_number()) throw InputError(where + "configurations: a value is not a number");
        values.push_back(v.get<double>());
      }
      p.configurations.push_back(std::move(values));
    }
    paths.push_back(std::move(p));
  }
  return paths;
}

}  // namespace

std::string pathName(std::size_t query, double weight) {
  return "query " + std::to_string(query) + ", w = " + numberText(weight);
}

std::vector<ViewPath> loadSweepPaths(const fs::path& folder, const roadmap::Roadmap& roadmap,
                                     const std::string& roadmap_label,
                                     std::span<const std::string> ids) {
  requireSameRoadmap(folder, roadmap, roadmap_label);
  const fs::path file = folder / "paths.jsonl";
  const std::vector<SavedPath> saved = readPaths(file, roadmap.info.joints.size());
  if (saved.empty()) throw InputError(file.string() + ": no paths (no query was solved)");
  std::vector<PathId> wanted;
  for (const std::string& id : ids) wanted.push_back(parseId(id));
  if (wanted.empty()) wanted.push_back({saved.front().query, std::nullopt});
  std::vector<ViewPath> out;
  for (std::size_t i = 0; i < wanted.size(); ++i) {
    const std::size_t before = out.size();
    for (const SavedPath& p : saved)
      if (p.query == wanted[i].query && (!wanted[i].weight || *wanted[i].weight == p.weight))
        out.push_back({pathName(p.query, p.weight), p.query, p.weight, p.configurations});
    if (out.size() == before)
      throw InputError("--path: " + (ids.empty() ? std::to_string(wanted[i].query) : ids[i]) +
                       ": no such path in " + file.string() +
                       " (ids are Q:W, a query and a weight of runs.csv with a solved path)");
  }
  return out;
}

}  // namespace privmap::view
