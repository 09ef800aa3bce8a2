// `privmap sweep --from-front DIR`: the sweep folder answered from a front folder's hulls.

#include <iostream>

#include "privmap/cli/front_command.hpp"
#include "privmap/cli/stage_file_inputs.hpp"
#include "privmap/cli/sweep_command.hpp"
#include "privmap/foundation/input_error.hpp"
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
  requireSafeStageOutput(o);
  const StageFileInputs in(o);
  const roadmap::Roadmap& r = in.roadmap;
  const LabelFile& labels = in.labels;
  requireFrontInput(o.roadmap.string(), "roadmap", r.checksum, front.roadmap_checksum,
                    front_folder);
  requireFrontInput(o.labels.string(), "labels", labels.checksum, front.labels_checksum,
                    front_folder);

  Hasher inputs;
  inputs.string("privmap sweep from front v1").string(front.inputs_hash);
  inputs.hash(sweepInputsHash(in.scene_file, r.checksum, labels.checksum, o));
  const StageFolderInputs folder_inputs = in.folderInputs(inputs.digest());
  OutputFolder folder(o.output, folder_inputs.inputs);

  SweepRun run;
  static_cast<StageQueries&>(run) = drawStageQueries(in.scene, r, labels, o, {}, in.names);
  const EdgeMeasures edges(r.graph, labels.labels, labels.info.bundleRays());
  const std::size_t regions = labels.info.regions.size();
  const std::vector<QueryHull> hulls =
      readHullPaths(front.hull_paths, (front_folder / "hull_paths.jsonl").string(), r.graph, edges,
                    regions, run.queries);
  HullSweep answers = sweepFromHulls(hulls, run.queries, edges, regions, o.weights);
  run.result = std::move(answers.result);
  for (const PathRecord& record : run.result.records) run.solved += record.solved;
  const nlohmann::json table = writeSweepFolder(folder, run, o, folder_inputs);
  folder.commit();

  out << "sweep: " << describeSweep(run) << ", from the hulls of " << front_folder.string() << " ("
      << answers.at_breakpoints << " answers at a breakpoint) -> " << o.output.string() << '\n';
  printWeightTable(table, out);
  return answers.at_breakpoints;
}

}  // namespace privmap::batch
