#include "privmap/experiment/experiment.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "privmap/foundation/input_error.hpp"
#include "privmap/foundation/text_format.hpp"
#include "privmap/foundation/utf8_text.hpp"
#include "privmap/foundation/yaml_input.hpp"
#include "privmap/labels/label_settings.hpp"
#include "privmap/labels/privacy_cost.hpp"
#include "privmap/roadmap/roadmap_settings.hpp"
#include "privmap/scenes/crowd.hpp"
#include "privmap/sweep/sweep_stage.hpp"
#include "study_fronts.hpp"
#include "study_planners.hpp"

namespace privmap::batch {

namespace {

/// The paper's weights as a YAML list's items: "1, 2, 5, 10, -2, -5, -10".
std::string paperWeightItems() {
  std::string out;
  for (const double w : paperWeights()) {
    if (!out.empty()) out += ", ";
    out += formatPrivacyWeights(std::span(&w, 1));
  }
  return out;
}

using yaml::YamlNode;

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

/// Fails at `node` with the problem, saying how to lift a size limit when that would help.
void failOn(const YamlNode& node, const SettingCheck& problem) {
  if (!problem) return;
  node.fail(problem->message +
            (problem->liftable ? "; " + std::string(kExperimentLiftHint) : std::string()));
}

/// A work size, checked as the command line checks it (`allow_large` lifts the default limit).
std::size_t readSize(const YamlNode& node, SettingCheck (*check)(double, bool), bool allow_large) {
  const double value = node.asDouble();
  failOn(node, check(value, allow_large));
  return static_cast<std::size_t>(value);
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

std::vector<double> readWeights(const YamlNode& node, bool allow_large) {
  const std::vector<YamlNode> items = node.items();
  if (items.empty())
    node.fail("list at least one privacy weight, e.g. [" + paperWeightItems() + "]");
  failOn(node, checkWeightCount(static_cast<double>(items.size()), allow_large));
  std::vector<double> weights;
  for (const YamlNode& item : items) {
    const double w = item.asDouble();
    // The cost model's own wording, moved behind this file's "<file>:<line>: <field>: ".
    try {
      batch::requireValidPrivacyWeight(w, item.field());
    } catch (const InputError& e) {
      const std::string message = e.what();
      const std::string prefix = item.field() + ": ";
      item.fail(message.rfind(prefix, 0) == 0 ? message.substr(prefix.size()) : message);
    }
    if (std::find(weights.begin(), weights.end(), w) != weights.end())
      item.fail("privacy weight " + numberText(w) + " is listed twice");
    weights.push_back(w);
  }
  return weights;
}

void readRoadmap(const YamlNode& node, StudyRoadmap& roadmap, bool allow_large) {
  node.allowOnly({"vertices", "seed"});
  if (const auto vertices = node.optional("vertices"))
    roadmap.vertices = readSize(*vertices, roadmap::checkVertexCount, allow_large);
  if (const auto seed = node.optional("seed")) roadmap.seed = readSeed(*seed);
}

void readReplicates(const YamlNode& node, StudyReplicates& replicates) {
  node.allowOnly({"roadmaps", "queries"});
  const auto count = [](const YamlNode& n) {
    const std::size_t v = readCount(n, 1);
    if (v > 100) n.fail("must be at most 100, found " + std::to_string(v));
    return v;
  };
  if (const auto roadmaps = node.optional("roadmaps")) replicates.roadmaps = count(*roadmaps);
  if (const auto queries = node.optional("queries")) replicates.queries = count(*queries);
}

/// The top-level `intervals`: the bootstrap of every interval.
stats::BootstrapSettings readIntervals(const YamlNode& node) {
  node.allowOnly({"resamples", "confidence", "seed"});
  stats::BootstrapSettings settings;
  if (const auto resamples = node.optional("resamples")) {
    settings.resamples = readCount(*resamples, 100);
    if (settings.resamples > 100000)
      resamples->fail("must be at most 100000, found " + std::to_string(settings.resamples));
  }
  if (const auto confidence = node.optional("confidence")) {
    settings.confidence = confidence->asDouble();
    if (!(settings.confidence >= 0.5 && settings.confidence < 1.0))
      confidence->fail("must be in [0.5, 1), found " + numberText(settings.confidence));
  }
  if (const auto seed = node.optional("seed")) settings.seed = readSeed(*seed);
  return settings;
}

/// A list of distinct plain names (cameras or people; whether the scene has them is checked
/// when the run loads it).
std::vector<std::string> readNames(const YamlNode& node, const char* what) {
  std::vector<std::string> names;
  for (const YamlNode& item : node.items()) {
    const std::string name = item.asString();
    if (const std::string problem = nameProblem(name); !problem.empty())
      item.fail(std::string("the ") + what + " name " + problem);
    if (std::find(names.begin(), names.end(), name) != names.end())
      item.fail(std::string(what) + " '" + name + "' is listed twice");
    names.push_back(name);
  }
  if (names.empty()) node.fail(std::string("list at least one ") + what);
  if (std::string_view(what) == "camera" && names.size() > kMaxLabelCameras)
    node.fail("at most " + std::to_string(kMaxLabelCameras) + " cameras");
  return names;
}

/// `focus: {cameras, targets, others_weight}`.
SweepFocus readFocus(const YamlNode& node) {
  node.allowOnly({"cameras", "targets", "others_weight"});
  SweepFocus focus;
  if (const auto cameras = node.optional("cameras")) focus.cameras = readNames(*cameras, "camera");
  if (const auto targets = node.optional("targets")) focus.targets = readNames(*targets, "person");
  if (const auto others = node.optional("others_weight")) {
    focus.others_weight = others->asDouble();
    if (!isValidPrivacyWeight(focus.others_weight))
      others->fail("privacy weight " + numberText(focus.others_weight) +
                   " is not allowed: |w| must be at least 1 and at most 1e6");
    if (focus.targets.empty())
      others->fail("weighs the people who are not targets; name the targets too");
  }
  return focus;
}

void readLabels(const YamlNode& node, StudyLabels& labels, bool allow_large) {
  node.allowOnly({"model", "occlusion", "rays", "resolution", "cameras"});
  if (const auto cameras = node.optional("cameras")) labels.cameras = readNames(*cameras, "camera");
  if (const auto model = node.optional("model")) {
    const std::string m = model->asString();
    const auto parsed = parseVisibilityModel(m);
    if (!parsed) model->fail("unknown model '" + m + "' (expected rays or analytic)");
    labels.visibility.model = *parsed;
  }
  if (const auto occlusion = node.optional("occlusion"))
    labels.visibility.occlusion = readSwitch(*occlusion);
  if (const auto rays = node.optional("rays"))
    labels.visibility.rays = readSize(*rays, checkRayCount, allow_large);
  if (const auto resolution = node.optional("resolution")) {
    const double r = resolution->asDouble();
    failOn(*resolution, checkResolution(r));
    labels.resolution = r;
  }
}

/// The fields `defaults` and a study share; each one given replaces (roadmap and labels:
/// merges over) what `study` holds.
void readSettings(const YamlNode& node, Study& study, bool allow_large) {
  if (const auto weights = node.optional("weights"))
    study.weights = readWeights(*weights, allow_large);
  if (const auto queries = node.optional("queries"))
    study.queries = readSize(*queries, checkQueryCount, allow_large);
  if (const auto seed = node.optional("seed")) study.seed = readSeed(*seed);
  if (const auto roadmap = node.optional("roadmap"))
    readRoadmap(*roadmap, study.roadmap, allow_large);
  if (const auto labels = node.optional("labels")) readLabels(*labels, study.labels, allow_large);
  if (const auto replicates = node.optional("replicates"))
    readReplicates(*replicates, study.replicates);
  if (const auto fronts = node.optional("fronts")) study.fronts = readStudyFronts(*fronts);
}

/// The scene file's top level, for the few fields checked here; nullopt when it does not parse
/// (the scene itself is loaded, and any fault in it reported, by the stage that uses it).
std::optional<YamlNode> sceneTopLevel(const std::filesystem::path& scene) {
  try {
    YamlNode root = YamlNode::loadFile(scene);
    if (root.isMap()) return root;
  } catch (const InputError&) {
  }
  return std::nullopt;
}

/// The study's cameras and targets checked against its scene (parsed, not built), so that a
/// name it lacks fails here, before any stage writes a file.
void checkCamerasAndTargets(const YamlNode& node, const Study& study) {
  const bool targets = !study.focus.targets.empty();
  if (study.labels.cameras.empty() && study.focus.cameras.empty() && !targets) return;
  const scenes::Scene scene = scenes::loadScene(study.scene);
  const auto at = [&](const char* section, const char* key) {
    const auto s = node.optional(section);
    return s && s->has(key) ? (*s)[key] : node;
  };
  const auto known = [](const std::vector<std::string>& names) {
    std::string out;
    for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
    return out;
  };
  std::vector<std::string> cameras{std::string(scenes::kGroupCamera)};
  for (const scenes::SceneCamera& c : scene.cameras) cameras.push_back(c.name);
  for (const std::string& name : study.labels.cameras)
    if (std::find(cameras.begin(), cameras.end(), name) == cameras.end())
      at("labels", "cameras")
          .fail("labels.cameras: unknown camera '" + name + "' (" +
                study.scene.filename().string() + " has: " + known(cameras) + ")");
  const std::vector<std::string> labelled = study.labels.cameras.empty()
                                                ? std::vector<std::string>{cameras.front()}
                                                : study.labels.cameras;
  for (const std::string& name : study.focus.cameras)
    if (std::find(labelled.begin(), labelled.end(), name) == labelled.end())
      at("focus", "cameras")
          .fail("focus.cameras: '" + name + "' is not among the labels' " + "cameras (" +
                known(labelled) + ")");
  std::vector<std::string> people;
  for (const scenes::PrivacyRegion& r : scene.regions) people.push_back(r.name);
  for (const std::string& name : study.focus.targets)
    if (std::find(people.begin(), people.end(), name) == people.end())
      at("focus", "targets")
          .fail("focus.targets: unknown person '" + name + "' (" + study.scene.filename().string() +
                " has: " + known(people) + ")");
}

/// Fails when the scene's `groups` list lacks the study's group.
void checkGroup(const YamlNode& node, const Study& study, const std::optional<YamlNode>& scene) {
  std::vector<std::string> groups;
  try {
    if (!scene || !scene->has("groups")) return;
    groups = (*scene)["groups"].asStrings();
  } catch (const InputError&) {
    return;
  }
  if (std::find(groups.begin(), groups.end(), study.group) != groups.end()) return;
  std::string known;
  for (const auto& g : groups) known += (known.empty() ? "" : ", ") + g;
  node.fail("study '" + study.name + "': the scene " + study.scene.filename().string() +
            " does not set up group '" + study.group + "' (it has: " + known + ")");
}

/// A crowd study's `crowd:` block: the scene's crowd fields (less count and seed) plus sizes
/// and seeds. Every crowd is generated once, in the region alone, to check that it fits.
StudyCrowd readStudyCrowd(const YamlNode& node) {
  StudyCrowd crowd;
  crowd.spec = scenes::readCrowdSpec(node, {"sizes", "seeds"}, /*count_and_seed=*/false);

  const YamlNode sizes = node["sizes"];
  const std::vector<YamlNode> size_items = sizes.items();
  if (size_items.empty()) sizes.fail("list at least one crowd size, e.g. [1, 2, 4, 8]");
  for (const YamlNode& item : size_items) {
    const std::size_t n = readCount(item, 1);
    if (std::find(crowd.sizes.begin(), crowd.sizes.end(), n) != crowd.sizes.end())
      item.fail("crowd size " + std::to_string(n) + " is listed twice");
    crowd.sizes.push_back(n);
  }

  if (const auto seeds = node.optional("seeds")) {
    if (seeds->isSequence()) {
      const std::vector<YamlNode> items = seeds->items();
      if (items.empty()) seeds->fail("list at least one seed, or give a count n for seeds 1..n");
      for (const YamlNode& item : items) {
        const std::uint64_t seed = readSeed(item);
        if (std::find(crowd.seeds.begin(), crowd.seeds.end(), seed) != crowd.seeds.end())
          item.fail("seed " + std::to_string(seed) + " is listed twice");
        crowd.seeds.push_back(seed);
      }
    } else {
      const long long n = seeds->asInteger();
      if (n < 1)
        seeds->fail("must be at least 1, found " + std::to_string(n) +
                    " (a number n means seeds 1..n; a list such as [0] names the seeds)");
      for (long long seed = 1; seed <= n; ++seed)
        crowd.seeds.push_back(static_cast<std::uint64_t>(seed));
    }
  } else {
    crowd.seeds = {1};
  }

  for (std::size_t i = 0; i < size_items.size(); ++i) {
    scenes::CrowdSpec spec = crowd.spec;
    spec.count = crowd.sizes[i];
    for (const std::uint64_t seed : crowd.seeds) {
      spec.seed = seed;
      try {
        scenes::generateCrowd(spec, {}, "seed " + std::to_string(seed));
      } catch (const InputError& e) {
        size_items[i].fail(e.what());
      }
    }
  }
  std::sort(crowd.sizes.begin(), crowd.sizes.end());
  return crowd;
}

/// A crowd study labels every crowd with occlusion on and off, so with the rays model and
/// without an `occlusion` of its own (the defaults' does not apply to it).
void checkCrowdLabels(const YamlNode& node, Study& study) {
  const std::optional<YamlNode> labels = node.optional("labels");
  if (study.labels.visibility.model != kernels::VisibilityModel::Rays) {
    const std::string message =
        "a crowd study labels with occlusion on and off, so with the rays model, not ";
    if (labels && labels->has("model")) (*labels)["model"].fail(message + "analytic");
    node["crowd"].fail(message +
                       "the analytic of defaults.labels.model (give the study "
                       "labels: {model: rays})");
  }
  if (labels && labels->has("occlusion"))
    (*labels)["occlusion"].fail("a crowd study labels with occlusion on and off: leave it out");
  study.labels.visibility.occlusion = true;
}

/// A crowd study's replicates are its crowd seeds: replicates of its own are an error, the
/// defaults' do not apply.
void checkCrowdReplicates(const YamlNode& node, Study& study) {
  if (const auto replicates = node.optional("replicates"))
    replicates->fail("a crowd study's replicates are its crowd seeds (crowd.seeds); leave it out");
  study.replicates = {};
}

/// A crowd study has no fronts: one of its own is an error, the defaults' does not apply.
void checkCrowdFronts(const YamlNode& node, Study& study) {
  if (const auto fronts = node.optional("fronts"); fronts && study.fronts)
    fronts->fail("a crowd study has no trade-off fronts; leave it out");
  study.fronts.reset();
}

Study readStudy(const YamlNode& node, const Study& defaults, std::size_t line, bool allow_large) {
  node.allowOnly({"name", "title", "scene", "group", "weights", "queries", "seed", "roadmap",
                  "labels", "replicates", "crowd", "fronts", "planners", "focus", "sensors"});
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
  const std::optional<YamlNode> scene_root = sceneTopLevel(study.scene);
  const YamlNode group = node["group"];
  study.group = group.asString();
  checkGroup(group, study, scene_root);

  readSettings(node, study, allow_large);
  if (const auto focus = node.optional("focus")) study.focus = readFocus(*focus);
  if (const auto sensors = node.optional("sensors")) {
    study.sensors = readSwitch(*sensors);
    if (study.sensors && study.labels.cameras.size() < 2)
      sensors->fail("compares cameras: give the study two or more in labels.cameras");
    if (study.sensors && !study.focus.whole())
      sensors->fail("chooses its own cameras and targets: leave the study's focus out");
  }
  if (const auto planners = node.optional("planners"))
    study.planners = readStudyPlanners(*planners, study);
  if (const auto crowd = node.optional("crowd")) {
    if (const auto planners = node.optional("planners"); planners && study.planners)
      planners->fail("a crowd study has no planner study; leave it out");
    if (scene_root && scene_root->has("crowd"))
      crowd->fail("study '" + study.name + "': the scene " + study.scene.filename().string() +
                  " has a crowd of its own; a crowd study's scene is the environment its crowds "
                  "join, so give it none");
    study.crowd = readStudyCrowd(*crowd);
    for (const char* field : {"focus", "sensors"})
      if (const auto given = node.optional(field))
        given->fail("a crowd study sees through its group's camera alone; leave it out");
    if (node.has("labels") && node["labels"].has("cameras"))
      node["labels"]["cameras"].fail("a crowd study sees through its group's camera alone");
    checkCrowdLabels(node, study);
    checkCrowdFronts(node, study);
    checkCrowdReplicates(node, study);
  }
  checkCamerasAndTargets(node, study);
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
  root.allowOnly({"name", "allow_large", "intervals", "defaults", "studies"});
  Experiment experiment;
  experiment.file = file;
  experiment.name = readName(root["name"]);
  if (const auto allow_large = root.optional("allow_large"))
    experiment.allow_large = readSwitch(*allow_large);
  if (const auto intervals = root.optional("intervals"))
    experiment.intervals = readIntervals(*intervals);

  Study defaults;
  if (const auto node = root.optional("defaults")) {
    node->allowOnly({"weights", "queries", "seed", "roadmap", "labels", "replicates", "fronts"});
    readSettings(*node, defaults, experiment.allow_large);
  }

  const YamlNode studies = root["studies"];
  const std::vector<YamlNode> items = studies.items();
  if (items.empty()) studies.fail("list at least one study");
  const std::vector<std::size_t> lines = studyLines(file, items.size());
  std::map<std::string, std::size_t> index;
  for (std::size_t i = 0; i < items.size(); ++i) {
    Study study = readStudy(items[i], defaults, lines[i], experiment.allow_large);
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
  std::string labels = describeVisibility(study.labels.visibility);
  std::string crowd;
  if (study.crowd) {
    const std::vector<std::size_t>& sizes = study.crowd->sizes;
    const std::size_t s = study.crowd->seeds.size();
    if (sizes.size() == 1)
      crowd = std::to_string(sizes[0]) + (sizes[0] == 1 ? " person" : " people");
    else
      crowd = std::to_string(sizes.front()) + "-" + std::to_string(sizes.back()) + " people (" +
              std::to_string(sizes.size()) + " sizes)";
    crowd = "crowd of " + crowd + " x " + std::to_string(s) + (s == 1 ? " seed, " : " seeds, ");
    labels = "rays " + std::to_string(study.labels.visibility.rays) + ", occlusion on and off";
  }
  std::string replicates;
  if (study.replicates.count() > 1) {
    const std::size_t r = study.replicates.roadmaps, s = study.replicates.queries;
    replicates = " x " + std::to_string(r) + (r == 1 ? " roadmap" : " roadmaps") + " x " +
                 std::to_string(s) + (s == 1 ? " query seed" : " query seeds");
  }
  const auto joined = [](const std::vector<std::string>& names) {
    std::string out;
    for (const std::string& n : names) out += (out.empty() ? "" : "+") + n;
    return out;
  };
  if (!study.labels.cameras.empty()) labels += ", cameras " + joined(study.labels.cameras);
  const SweepFocus& f = study.focus;
  if (!f.cameras.empty()) labels += ", weights see " + joined(f.cameras);
  if (!f.targets.empty())
    labels +=
        ", targets " + joined(f.targets) +
        (std::abs(f.others_weight) != 1.0 ? " (others w = " + numberText(f.others_weight) + ")"
                                          : "");
  return study.name + ": " + study.scene.filename().string() + " " + study.group + ", " + crowd +
         labels + ", " + std::to_string(w) + (w == 1 ? " weight" : " weights") + " x " +
         std::to_string(q) + (q == 1 ? " query" : " queries") + replicates;
}

}  // namespace privmap::batch
