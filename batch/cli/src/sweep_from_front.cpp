// `privmap sweep --from-front DIR`: the sweep folder answered from a front folder's hulls.

#include <iostream>

#include "privmap/cli/front_command.hpp"
#include "privmap/cli/sweep_command.hpp"
#include "privmap/foundation/input_error.hpp"
#include "privmap/foundation/stopwatch.hpp"
#include "privmap/fronts/hull_paths.hpp"

namespace privmap::batch {

namespace {

/// A query setting given on the command line must be the front's; otherwise it is taken.
template <class T>
void takeSetting(T& value, const T& front, bool given, const char* option,
                 const std::filesystem::path& folder) {
  if (given && value != front)
    throw InputError(std::string(option) + ": " + std::to_string(value) +
                     " differs from the front folder's " + std::to_string(front) + " (" +
                     (folder / "manifest.json").string() +
                     "); --from-front answers the front's queries, so leave it out");
  value = front;
}

void requireFrontInput(const std::string& file, const std::string& what, const ContentHash& found,
                       const std::string& recorded, const std::filesystem::path& folder) {
  if (found.hex() == recorded) return;
  throw InputError(file + ": " + what + " checksum: not the " + what + " the fronts in " +
                   folder.string() + " were computed on (" + found.hex() + ", the front's " +
                   recorded + ")");
}

}  // namespace

std::size_t sweepFromFrontCommand(SweepOptions o, const std::filesystem::path& front_folder,
                                  const GivenQuerySettings& given, std::ostream& out) {
  const FrontFolderRecord front = readFrontFolder(front_folder);
  takeSetting(o.queries, front.queries, given.queries, "--queries", front_folder);
  takeSetting(o.seed, front.seed, given.seed, "--seed", front_folder);
  takeSetting(o.query_vertices, front.query_vertices, given.query_vertices, "--query-vertices",
              front_folder);
  requireValidSweepSettings(o);
  const scenes::LoadedScene scene = scenes::LoadedScene::load(o.scene);
  const LabelFile labels = loadLabels(o.labels);
  const roadmap::Roadmap r = roadmap::loadRoadmap(o.roadmap);
  requireSweepInputsMatch(scene, r, labels,
                          {o.scene.string(), o.roadmap.string(), o.labels.string()});
  requireFrontInput(o.roadmap.string(), "roadmap", r.checksum, front.roadmap_checksum,
                    front_folder);
  requireFrontInput(o.labels.string(), "labels", labels.checksum, front.labels_checksum,
                    front_folder);

  Hasher scene_file, inputs;
  scene_file.fileBytes(o.scene);
  inputs.string("privmap sweep from front v1").string(front.inputs_hash);
  inputs.hash(sweepInputsHash(scene_file.digest(), r.checksum, labels.checksum, o));
  const SweepFolderInputs folder_inputs{o, scene, r, labels, scene_file.digest(), inputs.digest()};
  OutputFolder folder(o.output, folder_inputs.inputs);

  SweepRun run;
  const auto t0 = Clock::now();
  run.queries =
      drawStageQueries(scene, r, labels, {o.queries, o.seed, o.query_vertices, o.threads, {}});
  run.query_seconds = secondsSince(t0);
  const EdgeMeasures edges(r.graph, labels.labels, labels.info.bundleRays());
  const std::size_t regions = labels.info.regions.size();
  const std::vector<QueryHull> hulls =
      readHullPaths(front.hull_paths, (front_folder / "hull_paths.jsonl").string(), r.graph, edges,
                    regions, run.queries);
  HullSweep answers = sweepFromHulls(hulls, run.queries, edges, regions, o.weights);
  run.result = std::move(answers.result);
  for (const SweepQuery& q : run.queries)
    run.unattached += q.start.connections.empty() || q.goal.connections.empty();
  for (const PathRecord& record : run.result.records) run.solved += record.solved;
  const nlohmann::json table = writeSweepFolder(folder, run, folder_inputs);
  folder.commit();

  out << "sweep: " << describeSweep(run) << ", from the hulls of " << front_folder.string() << " ("
      << answers.at_breakpoints << " answers at a breakpoint) -> " << o.output.string() << '\n';
  printWeightTable(table, out);
  return answers.at_breakpoints;
}

}  // namespace privmap::batch
