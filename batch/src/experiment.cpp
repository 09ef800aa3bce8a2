#include "privmap/batch/experiment.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <map>
#include <optional>
#include <system_error>

#include "privmap/batch/label_command.hpp"
#include "privmap/roadmap/input_error.hpp"
#include "privmap/roadmap/privacy_cost.hpp"
#include "privmap/roadmap/yaml_input.hpp"

namespace privmap::batch {

namespace {

using yaml::YamlNode;

std::string shortest(double v) {
  char buffer[64];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, v);
  return ec == std::errc() ? std::string(buffer, end) : std::string("?");
}

/// A name that becomes a folder: [A-Za-z0-9_-]+.
std::string readName(const YamlNode& node) {
  const std::string name = node.asString();
  const bool ok = !name.empty() && std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
           c == '-';
  });
  if (!ok)
    node.fail("'" + name +
              "' is not a valid name: it names a folder, so use only letters, "
              "digits, '_' and '-'");
  return name;
}

std::size_t readCount(const YamlNode& node, long long minimum) {
  const long long v = node.asInteger();
  if (v < minimum)
    node.fail("must be at least " + std::to_string(minimum) + ", found " + std::to_string(v));
  return static_cast<std::size_t>(v);
}

std::uint64_t readSeed(const YamlNode& node) {
  const long long v = node.asInteger();
  if (v < 0) node.fail("must not be negative, found " + std::to_string(v));
  return static_cast<std::uint64_t>(v);
}

/// What YamlNode::asBool takes (true/false, on/off, yes/no), with a message that says so.
bool readSwitch(const YamlNode& node) {
  const std::string expected = "expected true or false (or on/off)";
  if (node.isMap() || node.isSequence()) node.fail(expected);
  try {
    return node.asBool();
  } catch (const InputError&) {
    node.fail(expected + ", found '" + node.asString() + "'");
  }
}

std::vector<double> readWeights(const YamlNode& node) {
  const std::vector<YamlNode> items = node.items();
  if (items.empty()) node.fail("list at least one privacy weight, e.g. [1, 2, 5, 10, -2, -5, -10]");
  std::vector<double> weights;
  for (const YamlNode& item : items) {
    const double w = item.asDouble();
    // The cost model's own wording, moved behind this file's "<file>:<line>: <field>: ".
    try {
      roadmap::requireValidPrivacyWeight(w, item.field());
    } catch (const InputError& e) {
      const std::string message = e.what();
      const std::string prefix = item.field() + ": ";
      item.fail(message.rfind(prefix, 0) == 0 ? message.substr(prefix.size()) : message);
    }
    if (std::find(weights.begin(), weights.end(), w) != weights.end())
      item.fail("privacy weight " + shortest(w) + " is listed twice");
    weights.push_back(w);
  }
  return weights;
}

void readRoadmap(const YamlNode& node, StudyRoadmap& roadmap) {
  node.allowOnly({"vertices", "seed"});
  if (const auto vertices = node.optional("vertices")) roadmap.vertices = readCount(*vertices, 2);
  if (const auto seed = node.optional("seed")) roadmap.seed = readSeed(*seed);
}

void readLabels(const YamlNode& node, StudyLabels& labels) {
  node.allowOnly({"model", "occlusion", "rays", "resolution"});
  if (const auto model = node.optional("model")) {
    const std::string m = model->asString();
    if (m == "rays")
      labels.visibility.model = kernels::VisibilityModel::Rays;
    else if (m == "analytic")
      labels.visibility.model = kernels::VisibilityModel::Analytic;
    else
      model->fail("unknown model '" + m + "' (expected rays or analytic)");
  }
  if (const auto occlusion = node.optional("occlusion"))
    labels.visibility.occlusion = readSwitch(*occlusion);
  if (const auto rays = node.optional("rays")) labels.visibility.rays = readCount(*rays, 1);
  if (const auto resolution = node.optional("resolution")) {
    const double r = resolution->asDouble();
    if (!(r > 0.0)) resolution->fail("must be greater than 0, found " + shortest(r));
    labels.resolution = r;
  }
}

/// The fields `defaults` and a study share; each one given replaces (roadmap and labels:
/// merges over) what `study` holds.
void readSettings(const YamlNode& node, Study& study) {
  if (const auto weights = node.optional("weights")) study.weights = readWeights(*weights);
  if (const auto queries = node.optional("queries")) study.queries = readCount(*queries, 1);
  if (const auto seed = node.optional("seed")) study.seed = readSeed(*seed);
  if (const auto roadmap = node.optional("roadmap")) readRoadmap(*roadmap, study.roadmap);
  if (const auto labels = node.optional("labels")) readLabels(*labels, study.labels);
}

/// Fails when the scene's `groups` list lacks the study's group. Only that list is read: the
/// scene itself is loaded (and any other fault in it reported) by the stage that uses it.
void checkGroup(const YamlNode& node, const Study& study) {
  std::vector<std::string> groups;
  try {
    const YamlNode scene = YamlNode::loadFile(study.scene);
    if (!scene.isMap() || !scene.has("groups")) return;
    groups = scene["groups"].asStrings();
  } catch (const InputError&) {
    return;
  }
  if (std::find(groups.begin(), groups.end(), study.group) != groups.end()) return;
  std::string known;
  for (const auto& g : groups) known += (known.empty() ? "" : ", ") + g;
  node.fail("study '" + study.name + "': the scene " + study.scene.filename().string() +
            " does not set up group '" + study.group + "' (it has: " + known + ")");
}

Study readStudy(const YamlNode& node, const Study& defaults, std::size_t line) {
  node.allowOnly(
      {"name", "title", "scene", "group", "weights", "queries", "seed", "roadmap", "labels"});
  Study study = defaults;
  study.line = line;
  study.name = readName(node["name"]);
  if (const auto title = node.optional("title")) study.title = title->asString();

  const YamlNode scene = node["scene"];
  study.scene = scene.asPath();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(study.scene, ec))
    scene.fail("study '" + study.name + "': cannot read the scene file '" + study.scene.string() +
               "'");
  const YamlNode group = node["group"];
  study.group = group.asString();
  checkGroup(group, study);

  readSettings(node, study);
  return study;
}

/// 1-based line of each item of `studies`. YamlNode keeps its marks to itself, so the file is
/// parsed a second time (it parsed once already; this cannot fail short of a race).
std::vector<std::size_t> studyLines(const std::filesystem::path& file, std::size_t count) {
  std::vector<std::size_t> lines(count, 0);
  try {
    const YAML::Node root = YAML::LoadFile(file.string());
    const YAML::Node studies = root["studies"];
    if (!studies.IsSequence()) return lines;
    for (std::size_t i = 0; i < count && i < studies.size(); ++i)
      lines[i] = static_cast<std::size_t>(studies[i].Mark().line + 1);
  } catch (const YAML::Exception&) {
  }
  return lines;
}

}  // namespace

Experiment loadExperiment(const std::filesystem::path& file) {
  const YamlNode root = YamlNode::loadFile(file);
  root.allowOnly({"name", "defaults", "studies"});
  Experiment experiment;
  experiment.file = file;
  experiment.name = readName(root["name"]);

  Study defaults;
  if (const auto node = root.optional("defaults")) {
    node->allowOnly({"weights", "queries", "seed", "roadmap", "labels"});
    readSettings(*node, defaults);
  }

  const YamlNode studies = root["studies"];
  const std::vector<YamlNode> items = studies.items();
  if (items.empty()) studies.fail("list at least one study");
  const std::vector<std::size_t> lines = studyLines(file, items.size());
  std::map<std::string, std::size_t> index;
  for (std::size_t i = 0; i < items.size(); ++i) {
    Study study = readStudy(items[i], defaults, lines[i]);
    const auto [it, fresh] = index.emplace(study.name, i);
    if (!fresh) {
      const Study& first = experiment.studies[it->second];
      items[i]["name"].fail("the name '" + study.name + "' is already used by studies[" +
                            std::to_string(it->second) + "] (line " + std::to_string(first.line) +
                            ")");
    }
    experiment.studies.push_back(std::move(study));
  }
  return experiment;
}

std::string describeStudy(const Study& study) {
  const std::size_t w = study.weights.size(), q = study.queries;
  return study.name + ": " + study.scene.filename().string() + " " + study.group + ", " +
         describeVisibility(study.labels.visibility) + ", " + std::to_string(w) +
         (w == 1 ? " weight" : " weights") + " x " + std::to_string(q) +
         (q == 1 ? " query" : " queries");
}

}  // namespace privmap::batch
