#include "privmap/cli/audit_command.hpp"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "privmap/audit/audit_outputs.hpp"
#include "privmap/audit/audit_stage.hpp"
#include "privmap/cli/commands.hpp"
#include "privmap/cli/config_csv.hpp"
#include "privmap/cli/option_checks.hpp"
#include "privmap/cli/progress_bar.hpp"
#include "privmap/cli/stage_file_inputs.hpp"
#include "privmap/experiment/run_manifest.hpp"
#include "privmap/foundation/input_error.hpp"
#include "privmap/foundation/output_folder.hpp"
#include "privmap/foundation/output_path.hpp"
#include "privmap/labels/label_settings.hpp"

namespace privmap::batch {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

/// The trajectory files: each file as given, each folder's *.csv files in name order.
std::vector<fs::path> trajectoryFiles(const std::vector<fs::path>& given) {
  if (given.empty()) throw InputError("--trajectory: give at least one trajectory file or folder");
  std::vector<fs::path> files;
  for (const fs::path& p : given) {
    if (!fs::is_directory(p)) {
      files.push_back(p);
      continue;
    }
    std::vector<fs::path> inside;
    for (const auto& entry : fs::directory_iterator(p))
      if (entry.is_regular_file() && entry.path().extension() == ".csv")
        inside.push_back(entry.path());
    if (inside.empty())
      throw InputError(p.string() + ": --trajectory: the folder has no .csv file");
    std::sort(inside.begin(), inside.end());
    files.insert(files.end(), inside.begin(), inside.end());
  }
  return files;
}

std::vector<Trajectory> readTrajectories(const std::vector<fs::path>& files,
                                         const roadmap::RobotModel& robot,
                                         const roadmap::PlanningGroup& group) {
  std::vector<Trajectory> trajectories;
  for (const fs::path& file : files) {
    const std::string name = file.string();
    if (name.find_first_of(",\n\"") != std::string::npos)
      throw InputError(name +
                       ": --trajectory: a file name with a comma, quote or line break "
                       "cannot name a row of audit.csv");
    TimedConfigurations table = readTimedConfigurations(file, robot, group);
    if (table.rows.size() < 2)
      throw InputError(name + ": a trajectory needs at least 2 waypoints, found " +
                       std::to_string(table.rows.size()));
    trajectories.push_back({name, std::move(table.rows), std::move(table.times)});
  }
  return trajectories;
}

/// The inputs hash of an audit folder: the files' bytes, the checksums and every setting.
ContentHash auditInputsHash(const AuditOptions& o, const std::vector<fs::path>& files,
                            const std::optional<StageFileInputs>& stage, const std::string& group,
                            const kernels::VisibilitySettings& visibility, double resolution) {
  Hasher h;
  h.string("privmap audit v1").fileBytes(o.scene).string(group);
  // Cameras chosen without labels (the labels' checksum covers theirs); none keeps the hash of
  // an audit before cameras could be chosen.
  for (const std::string& c : o.cameras) h.string("camera").string(c);
  if (stage) h.hash(stage->roadmap.checksum).hash(stage->labels.checksum);
  h.string(visibilityJson(visibility).dump()).f64(resolution).f64(o.settings.epsilon);
  for (const fs::path& f : files) h.string(f.string()).fileBytes(f);
  return h.digest();
}

json manifestJson(const AuditOptions& o, const ContentHash& inputs,
                  const AuditMeasurement& measured, std::size_t trajectories) {
  json m = manifestHeader("privmap-audit", 1);
  m.update({{"inputs_hash", inputs.hex()},
            {"command", o.command},
            {"scene", o.scene.string()},
            {"group", measured.group},
            {"roadmap", o.roadmap.empty() ? json() : json(o.roadmap.string())},
            {"labels", o.labels.empty() ? json() : json(o.labels.string())},
            {"visibility", visibilityJson(measured.visibility)},
            {"cameras", measured.cameras},
            {"resolution", measured.resolution},
            {"epsilon", o.settings.epsilon},
            {"trajectories", trajectories}});
  return m;
}

}  // namespace

std::vector<TrajectoryAudit> auditCommand(const AuditOptions& o, std::ostream& out) {
  require(checkAuditEpsilon(o.settings.epsilon), "--epsilon", {});
  if (o.roadmap.empty() != o.labels.empty())
    throw InputError(o.roadmap.empty() ? "--labels: needs the roadmap it labels (--roadmap)"
                                       : "--roadmap: needs its labels (--labels)");
  const std::vector<fs::path> files = trajectoryFiles(o.trajectories);
  if (!o.output.empty()) {
    if (o.roadmap.empty())
      requireSafeOutput("-o", o.output, {{"--scene", o.scene}});
    else
      requireSafeStageOutput({o.scene, o.roadmap, o.labels, o.output, false, o.command});
    for (const fs::path& f : files) requireSafeOutput("-o", o.output, {{"--trajectory", f}});
  }

  // With a roadmap, the scene, roadmap and labels are checked against each other, and the
  // trajectories are measured with the labels' camera model and resolution.
  std::optional<StageFileInputs> stage;
  std::optional<scenes::LoadedScene> scene_only;
  if (!o.roadmap.empty())
    stage.emplace(StageFiles{o.scene, o.roadmap, o.labels, o.output, false, o.command});
  else
    scene_only.emplace(scenes::LoadedScene::load(o.scene));
  const scenes::LoadedScene& scene = stage ? stage->scene : *scene_only;
  std::optional<AuditAgainst> against;
  if (stage) against.emplace(AuditAgainst{stage->roadmap, stage->labels, o.roadmap.string()});
  AuditRequest request;
  request.group = o.group;
  request.visibility = o.visibility;
  request.resolution = o.resolution;
  request.cameras = o.cameras;
  const AuditMeasurement measurement = auditMeasurement(request, against ? &*against : nullptr);
  const std::string& group = measurement.group;
  const kernels::VisibilitySettings& visibility = measurement.visibility;
  const double resolution = measurement.resolution;

  const roadmap::ConfigurationChecker checker = scene.checker(group);
  const std::vector<Trajectory> trajectories =
      readTrajectories(files, checker.robot(), checker.group());
  std::optional<OutputFolder> folder;
  ContentHash inputs;
  if (!o.output.empty()) {
    inputs = auditInputsHash(o, files, stage, group, visibility, resolution);
    folder.emplace(o.output, inputs);  // refuses a folder of other results first
  }

  const Progress progress = progressBars(o.quiet || trajectories.size() < 100);
  const std::vector<TrajectoryAudit> audits = auditInScene(
      scene, measurement, against ? &*against : nullptr, trajectories, o.settings, progress);

  std::vector<std::string> regions;
  for (const auto& r : scene.scene.regions) regions.push_back(r.name);
  std::string jsonl;
  const std::vector<std::string>& cameras = measurement.cameras;
  for (const TrajectoryAudit& a : audits) jsonl += auditJson(a, regions, cameras).dump() + "\n";
  if (folder) {
    folder->write("audit.csv", auditCsv(audits, regions, cameras, stage.has_value()));
    folder->write("audit.jsonl", jsonl);
    folder->write("manifest.json",
                  manifestJson(o, inputs, measurement, audits.size()).dump(2) + "\n");
    folder->commit();
  }
  if (o.json) {
    out << jsonl;
  } else {
    for (const TrajectoryAudit& a : audits) out << "audit: " << describeAudit(a, regions) << '\n';
    if (folder)
      out << "audit: " << audits.size() << " trajectories -> " << o.output.string() << '\n';
  }
  return audits;
}

void addAuditCommand(CLI::App& app, const std::string& command_line) {
  auto* cmd = app.add_subcommand(
      "audit", "What the camera saw along trajectories, and the privacy weights they fit");
  struct Args {
    AuditOptions options;
    VisibilityOptions visibility;
  };
  auto args = std::make_shared<Args>();
  AuditOptions& o = args->options;
  o.command = command_line;
  cmd->add_option("--scene", o.scene, "Scene YAML")->required();
  cmd->add_option("--group", o.group,
                  "Planning group the trajectories move (default: the roadmap's)");
  cmd->add_option("--trajectory", o.trajectories,
                  "Trajectory CSV (joint-name header, optional time column), or a folder of them; "
                  "repeatable")
      ->required();
  cmd->add_option("--roadmap", o.roadmap, "Labelled roadmap to compare with (needs --labels)");
  cmd->add_option("--labels", o.labels, "Labels of the roadmap (their camera model is used)");
  cmd->add_option("--cameras", o.cameras,
                  "Cameras to look through without --labels, by name (default: the group's own, "
                  "'camera'); with --labels theirs are used")
      ->delimiter(',');
  cmd->add_option("--epsilon", o.settings.epsilon,
                  "Near-optimal margin: weights under which a trajectory costs at most (1 + e) x "
                  "the best")
      ->capture_default_str();
  addVisibilityOptions(*cmd, args->visibility,
                       "Longest labelled segment without --labels (default: 0.05)");
  addThreadsOption(*cmd, o.settings.threads);
  cmd->add_flag("--json", o.json, "Print one JSON document per trajectory");
  cmd->add_flag("--quiet", o.quiet, "No progress bar");
  cmd->add_option("-o,--output", o.output, "Folder to write audit.csv, audit.jsonl, manifest.json");
  cmd->callback([args, cmd] {
    AuditOptions& o = args->options;
    const VisibilityOptions& v = args->visibility;
    if (!o.labels.empty())
      for (const char* given : {"--model", "--occlusion", "--rays", "--resolution", "--cameras"})
        if (cmd->count(given))
          throw InputError(std::string(given) +
                           ": with --labels the labels' own cameras, camera "
                           "model and resolution are used; leave it out");
    o.visibility = visibilitySettings(v.model, v.occlusion, v.rays, false);
    if (cmd->count("--resolution")) o.resolution = v.resolution;
    auditCommand(o, std::cout);
  });
}

}  // namespace privmap::batch
