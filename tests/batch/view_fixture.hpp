#pragma once
// The tiny scene's arm roadmap, its labels and a sweep that saved its paths: what the viewer
// and glTF tests show. Made through the privmap executable in a temporary folder.

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "command_runner.hpp"
#include "labelled_tiny.hpp"

namespace privmap::test {

struct SweptTiny : LabelledTiny {
  std::filesystem::path sweep;

  SweptTiny() {
    sweep = dir / "sweep";
    const CommandRun run = privmap(
        "sweep --scene " + scene.string() + " --roadmap " + roadmap.string() + " --labels " +
        labels.string() + " --queries 6 --weights 1,5,-5 --save-paths -o " + sweep.string());
    EXPECT_EQ(run.status, 0) << run.err;
  }

  /// The inputs options of `privmap view` / `export --format gltf`.
  std::string inputs() const {
    return "--scene " + scene.string() + " --roadmap " + roadmap.string() + " --labels " +
           labels.string() + " --paths " + sweep.string();
  }

  /// The rows of runs.csv as maps of column to text.
  std::vector<std::map<std::string, std::string>> runs() const {
    std::istringstream in(readAll(sweep / "runs.csv"));
    std::vector<std::string> header;
    std::vector<std::map<std::string, std::string>> rows;
    for (std::string line; std::getline(in, line);) {
      std::vector<std::string> fields;
      std::stringstream s(line);
      for (std::string f; std::getline(s, f, ',');) fields.push_back(f);
      if (header.empty()) {
        header = fields;
        continue;
      }
      std::map<std::string, std::string> row;
      for (std::size_t i = 0; i < header.size() && i < fields.size(); ++i)
        row[header[i]] = fields[i];
      rows.push_back(row);
    }
    return rows;
  }

  /// The saved paths, one JSON object each.
  std::vector<nlohmann::json> paths() const {
    std::istringstream in(readAll(sweep / "paths.jsonl"));
    std::vector<nlohmann::json> out;
    for (std::string line; std::getline(in, line);)
      if (!line.empty()) out.push_back(nlohmann::json::parse(line));
    return out;
  }
};

}  // namespace privmap::test
