#include "privmap/experiment/replicate_runs.hpp"

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "privmap/foundation/input_error.hpp"
#include "privmap/foundation/text_format.hpp"

namespace privmap::batch {

namespace {

namespace fs = std::filesystem;

std::vector<std::string> readLines(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw InputError(file.string() + ": cannot read the replicate's runs");
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) lines.push_back(line);
  if (lines.empty()) throw InputError(file.string() + ": empty, expected a header");
  return lines;
}

/// The fields of a CSV line; a field in double quotes may hold commas and "" for a quote.
std::vector<std::string> csvFields(const std::string& line) {
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted && c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
      fields.back() += '"';
      ++i;
    } else if (c == '"') {
      quoted = !quoted;
    } else if (c == ',' && !quoted) {
      fields.emplace_back();
    } else {
      fields.back() += c;
    }
  }
  return fields;
}

/// A field as a number; empty is missing (NaN).
double number(const std::string& field, const fs::path& file, std::size_t line) {
  if (field.empty()) return std::nan("");
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(field, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != field.size())
    throw InputError(file.string() + ":" + std::to_string(line) + ": '" + field +
                     "' is not a number");
  return v;
}

}  // namespace

RunTable readReplicateRuns(const std::vector<ReplicateRuns>& replicates,
                           const std::vector<double>& weights,
                           const std::vector<std::string>& regions) {
  RunTable t;
  t.weights = weights;
  t.columns.resize(weights.size());
  for (const ReplicateRuns& r : replicates) {
    const std::vector<std::string> lines = readLines(r.runs_csv);
    const std::vector<std::string> header = csvFields(lines[0]);
    std::map<std::string, std::size_t> at;
    for (std::size_t i = 0; i < header.size(); ++i) at[header[i]] = i;
    const auto column = [&](const std::string& name) {
      const auto it = at.find(name);
      if (it == at.end()) throw InputError(r.runs_csv.string() + ":1: no column '" + name + "'");
      return it->second;
    };
    const std::size_t weight = column("weight"), solved = column("solved"),
                      fraction = column("violation_fraction"), length = column("length"),
                      exposure = column("exposure"), ratio = column("length_ratio"),
                      ends = column("ends_in_view");
    std::vector<std::size_t> seen;
    for (const std::string& region : regions) seen.push_back(column("seen:" + region));
    if ((lines.size() - 1) % weights.size() != 0)
      throw InputError(r.runs_csv.string() + ": " + std::to_string(lines.size() - 1) +
                       " rows, not a whole number of queries x " + std::to_string(weights.size()) +
                       " weights");
    const std::size_t queries = (lines.size() - 1) / weights.size();
    if (t.roadmap_seeds.empty() || t.roadmap_seeds.back() != r.roadmap_seed) {
      t.roadmap_seeds.push_back(r.roadmap_seed);
      t.roadmap_rows.push_back(0);
    }
    const std::size_t first = t.rows();
    t.roadmap_rows.back() += queries;
    for (std::size_t q = 0; q < queries; ++q) t.addRow(regions.size());
    for (std::size_t l = 1; l < lines.size(); ++l) {
      const std::vector<std::string> f = csvFields(lines[l]);
      if (f.size() != header.size())
        throw InputError(r.runs_csv.string() + ":" + std::to_string(l + 1) + ": " +
                         std::to_string(f.size()) + " fields, the header has " +
                         std::to_string(header.size()));
      const std::size_t w = (l - 1) % weights.size(), row = first + (l - 1) / weights.size();
      if (number(f[weight], r.runs_csv, l + 1) != weights[w])
        throw InputError(r.runs_csv.string() + ":" + std::to_string(l + 1) + ": weight " +
                         f[weight] + " where the study's weights have " + numberText(weights[w]));
      if (f[solved] != "1") continue;
      WeightColumns& c = t.columns[w];
      ++c.solved;
      const double vf = number(f[fraction], r.runs_csv, l + 1);
      c.violation_fraction[row] = vf;
      if (f[ends] == "0") c.violation_fraction_ends_out_of_view[row] = vf;
      c.length[row] = number(f[length], r.runs_csv, l + 1);
      c.length_ratio[row] = number(f[ratio], r.runs_csv, l + 1);
      c.exposure[row] = number(f[exposure], r.runs_csv, l + 1);
      for (std::size_t i = 0; i < seen.size(); ++i)
        c.seen[i][row] = number(f[seen[i]], r.runs_csv, l + 1);
    }
  }
  return t;
}

std::string pooledRunsCsv(const std::vector<ReplicateRuns>& replicates) {
  std::string out;
  for (std::size_t i = 0; i < replicates.size(); ++i) {
    const std::vector<std::string> lines = readLines(replicates[i].runs_csv);
    if (i == 0) out += "roadmap_seed,query_seed," + lines[0] + "\n";
    const std::string seeds = std::to_string(replicates[i].roadmap_seed) + "," +
                              std::to_string(replicates[i].query_seed) + ",";
    for (std::size_t l = 1; l < lines.size(); ++l) out += seeds + lines[l] + "\n";
  }
  return out;
}

}  // namespace privmap::batch
