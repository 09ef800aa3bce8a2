#include "privmap/experiment/front_folder.hpp"

#include <fstream>

#include "privmap/foundation/input_error.hpp"
#include "privmap/fronts/front_outputs.hpp"
#include "privmap/fronts/hull_paths.hpp"

namespace privmap::batch {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

json manifestJson(const FrontRun& run, const FrontOptions& o, const StageFolderInputs& in) {
  return stageManifest("privmap-fronts", 1, o, in,
                       {{"queries", o.queries},
                        {"seed", o.seed},
                        {"query_vertices", o.query_vertices},
                        {"full", o.full},
                        {"budgets", o.full ? json(o.budgets) : json::array()},
                        {"weights", o.weights},
                        {"save_paths", o.save_paths},
                        {"threads", o.threads}},
                       {{"solved", run.solved},
                        {"unattached_queries", run.unattached},
                        {"query_seconds", run.query_seconds},
                        {"front_seconds", run.result.seconds}});
}

std::string readText(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in)
    throw InputError(file.string() + ": cannot read it (is " + file.parent_path().string() +
                     " a folder written by privmap front?)");
  return {std::istreambuf_iterator<char>(in), {}};
}

/// manifest[path...] of the expected JSON type, or an InputError naming the field.
const json& field(const json& manifest, const fs::path& file,
                  std::initializer_list<const char*> path, json::value_t type) {
  const json* j = &manifest;
  std::string name;
  for (const char* key : path) {
    if (!name.empty()) name += '.';
    name += key;
    if (!j->is_object() || !j->contains(key))
      throw InputError(file.string() + ": " + name + ": missing");
    j = &(*j)[key];
  }
  const bool ok =
      j->type() == type || (type == json::value_t::number_unsigned && j->is_number_unsigned());
  if (!ok) throw InputError(file.string() + ": " + name + ": unexpected value " + j->dump());
  return *j;
}

}  // namespace

ContentHash frontInputsHash(const ContentHash& scene_file, const ContentHash& roadmap_checksum,
                            const ContentHash& labels_checksum, const FrontOptions& o) {
  Hasher h;
  h.string("privmap fronts v2");  // bump when a file of the folder changes
  h.hash(scene_file).hash(roadmap_checksum).hash(labels_checksum);
  h.u64(o.queries).u64(o.seed).u64(o.query_vertices).u64(o.full).u64(o.save_paths);
  h.f64s(o.full ? o.budgets : std::vector<double>{}).f64s(o.weights);
  return h.digest();
}

json writeFrontFolder(OutputFolder& folder, const FrontRun& run, const FrontOptions& options,
                      const StageFolderInputs& in) {
  const LabelInfo& info = in.labels.info;
  const bool has_exposure = info.bundleRays() > 0;
  const TradeOffResult& r = run.result;
  folder.write("fronts.csv", frontsCsv(r, has_exposure));
  folder.write("hull_paths.jsonl", hullPathsJsonl(r));
  folder.write("curves.csv", curvesCsv(weightCurves(r)));
  folder.write("timings.csv", frontTimingsCsv(r));
  if (r.full) folder.write("budgets.csv", budgetsCsv(r, options.budgets));
  const std::span<const double> budgets =
      r.full ? std::span<const double>(options.budgets) : std::span<const double>();
  json summary = frontSummary(r, run.at_weights, budgets, info.regions, has_exposure);
  folder.write("summary.json", summary.dump(2) + "\n");
  if (options.save_paths)
    folder.write("paths.jsonl", frontPathsJsonl(r, in.roadmap.graph, run.queries));
  folder.write("manifest.json", manifestJson(run, options, in).dump(2) + "\n");
  return summary;
}

FrontFolderRecord readFrontFolder(const fs::path& folder) {
  const fs::path file = folder / "manifest.json";
  const json m = json::parse(readText(file), nullptr, false);
  using V = json::value_t;
  if (!m.is_object() || m.value("format", "") != "privmap-fronts")
    throw InputError(file.string() +
                     ": format: not a front folder's manifest (expected "
                     "\"privmap-fronts\", written by privmap front)");
  FrontFolderRecord r;
  r.folder = folder;
  r.queries = field(m, file, {"settings", "queries"}, V::number_unsigned).get<std::size_t>();
  r.seed = field(m, file, {"settings", "seed"}, V::number_unsigned).get<std::uint64_t>();
  r.query_vertices = field(m, file, {"settings", "query_vertices"}, V::boolean).get<bool>();
  r.roadmap_checksum =
      field(m, file, {"inputs", "roadmap", "checksum"}, V::string).get<std::string>();
  r.labels_checksum =
      field(m, file, {"inputs", "labels", "checksum"}, V::string).get<std::string>();
  r.inputs_hash = field(m, file, {"inputs_hash"}, V::string).get<std::string>();
  r.hull_paths = readText(folder / "hull_paths.jsonl");
  return r;
}

}  // namespace privmap::batch
