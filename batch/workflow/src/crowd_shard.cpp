#include "privmap/workflow/crowd_shard.hpp"

#include <fstream>
#include <map>
#include <nlohmann/json.hpp>

#include "privmap/experiment/crowd_study_folder.hpp"
#include "privmap/experiment/run_manifest.hpp"
#include "privmap/foundation/input_error.hpp"
#include "privmap/foundation/output_folder.hpp"
#include "privmap/labels/label_file.hpp"
#include "privmap/workflow/workflow_plan.hpp"
#include "shard_files.hpp"

namespace privmap::workflow {

namespace fs = std::filesystem;
using batch::CrowdInstanceResult;
using batch::CrowdRun;
using nlohmann::json;

namespace {

constexpr const char* kShardFormat = "privmap-crowd-shard";

std::string studyName(const batch::CrowdStageInputs& in) {
  return in.manifest.at("study").get<std::string>();
}

/// What a shard folder is computed from: the study's inputs and which seeds it runs.
ContentHash shardInputsHash(const batch::CrowdStageInputs& in, std::size_t shard,
                            std::size_t shards, const std::vector<std::uint64_t>& seeds) {
  Hasher h;
  h.string("privmap crowd shard v1").hash(in.key).u64(shard).u64(shards).u64(seeds.size());
  for (const std::uint64_t s : seeds) h.u64(s);
  return h.digest();
}

json statsJson(const batch::CrowdInstanceStats& s) {
  return {{"size", s.size},
          {"seed", s.seed},
          {"people", s.people},
          {"edges", s.edges},
          {"blocked_edges", s.blocked_edges},
          {"checked_edges", s.checked_edges},
          {"labelled_edges", s.labelled_edges},
          {"mask_seconds", bits(s.mask_seconds)},
          {"label_seconds", bits(s.label_seconds)},
          {"query_seconds", bits(s.query_seconds)},
          {"search_seconds", bits(s.search_seconds)},
          {"segments", s.segments},
          {"rays_traced", s.rays_traced},
          {"violating_length_fraction", bits(s.violating_length_fraction)},
          {"violating_length_fraction_unoccluded", bits(s.violating_length_fraction_unoccluded)}};
}

batch::CrowdInstanceStats statsFrom(const json& j) {
  batch::CrowdInstanceStats s;
  s.size = j.at("size").get<std::size_t>();
  s.seed = j.at("seed").get<std::uint64_t>();
  s.people = j.at("people").get<std::size_t>();
  s.edges = j.at("edges").get<std::size_t>();
  s.blocked_edges = j.at("blocked_edges").get<std::size_t>();
  s.checked_edges = j.at("checked_edges").get<std::size_t>();
  s.labelled_edges = j.at("labelled_edges").get<std::size_t>();
  s.mask_seconds = fromBits(j.at("mask_seconds"));
  s.label_seconds = fromBits(j.at("label_seconds"));
  s.query_seconds = fromBits(j.at("query_seconds"));
  s.search_seconds = fromBits(j.at("search_seconds"));
  s.segments = j.at("segments").get<std::uint64_t>();
  s.rays_traced = j.at("rays_traced").get<std::uint64_t>();
  s.violating_length_fraction = fromBits(j.at("violating_length_fraction"));
  s.violating_length_fraction_unoccluded = fromBits(j.at("violating_length_fraction_unoccluded"));
  return s;
}

/// A run as one row: query, weight, planned with occlusion, solved, length, length ratio,
/// violation fraction (occluded, unoccluded), exposure, path vertices, ends in view.
json runJson(const CrowdRun& r) {
  return json::array({r.query, bits(r.weight), r.planned_with_occlusion, r.solved, bits(r.length),
                      bits(r.length_ratio), bits(r.violation_fraction),
                      bits(r.violation_fraction_unoccluded), bits(r.exposure), r.path_vertices,
                      r.ends_in_view});
}

CrowdRun runFrom(const json& j) {
  CrowdRun r;
  r.query = j.at(0).get<std::size_t>();
  r.weight = fromBits(j.at(1));
  r.planned_with_occlusion = j.at(2).get<bool>();
  r.solved = j.at(3).get<bool>();
  r.length = fromBits(j.at(4));
  r.length_ratio = fromBits(j.at(5));
  r.violation_fraction = fromBits(j.at(6));
  r.violation_fraction_unoccluded = fromBits(j.at(7));
  r.exposure = fromBits(j.at(8));
  r.path_vertices = j.at(9).get<std::size_t>();
  r.ends_in_view = j.at(10).get<std::uint8_t>();
  return r;
}

std::string readBytes(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string() + ": missing from its crowd shard");
  return {std::istreambuf_iterator<char>(in), {}};
}

std::vector<std::uint64_t> seedsOf(const batch::CrowdStageInputs& in, std::size_t shard,
                                   std::size_t shards) {
  return shardSeeds(in.settings.seeds, shard, shards);
}

}  // namespace

fs::path crowdShardFolder(const batch::CrowdStageInputs& in, std::size_t shard,
                          std::size_t shards) {
  return shardFolder(in.root, "crowd", studyName(in), in.key, shard, shards);
}

batch::RunStageOutput runCrowdShard(const batch::CrowdStageInputs& in, std::size_t shard,
                                    std::size_t shards) {
  const std::vector<std::uint64_t> seeds = seedsOf(in, shard, shards);
  const ContentHash inputs = shardInputsHash(in, shard, shards, seeds);
  const fs::path folder = crowdShardFolder(in, shard, shards);
  const std::string what = "shard " + std::to_string(shard + 1) + "/" + std::to_string(shards);
  if (recordedInputsHash(folder) == inputs.hex()) {
    in.log(what + ": cached");
    return {folder, inputs, true};
  }
  OutputFolder out(folder, inputs);
  batch::CrowdStudySettings settings = in.settings;
  settings.seeds = seeds;
  const batch::CrowdStudyResult study =
      batch::runCrowdStudy(in.environment, in.group, in.roadmap, settings, in.log, in.progress);
  json instances = json::array();
  for (const CrowdInstanceResult& i : study.instances) {
    json runs = json::array();
    for (const CrowdRun& r : i.runs) runs.push_back(runJson(r));
    json labels = json::array();
    for (const batch::CrowdLabelFile& f : i.labels) {
      const std::string name = batch::crowdLabelFileName(i, f);
      out.write(name, batch::serializeLabels(f.info, f.labels));
      labels.push_back(name);
    }
    instances.push_back({{"size", i.size},
                         {"seed", i.seed},
                         {"stats", statsJson(i.stats)},
                         {"labels", std::move(labels)},
                         {"runs", std::move(runs)}});
  }
  out.write("instances.json", instances.dump() + "\n");
  json manifest = batch::manifestHeader(kShardFormat, 1);
  manifest.update({{"inputs_hash", inputs.hex()},
                   {"study", studyName(in)},
                   {"study_inputs_hash", in.key.hex()},
                   {"shard", shard + 1},
                   {"shards", shards},
                   {"seeds", seeds},
                   {"sizes", in.settings.sizes},
                   {"results",
                    {{"instances", study.summary.instances},
                     {"runs", study.summary.runs},
                     {"solved", study.summary.solved},
                     {"envelope_seconds", study.summary.envelope_seconds},
                     {"seconds", study.summary.seconds}}}});
  out.write("manifest.json", manifest.dump(2) + "\n");
  out.commit();
  in.log(what + ": " + std::to_string(study.summary.instances) + " crowds (seeds " +
         std::to_string(seeds.front()) + "-" + std::to_string(seeds.back()) + ")");
  return {folder, inputs, false};
}

batch::RunStageOutput mergeCrowdShards(const batch::CrowdStageInputs& in, std::size_t shards) {
  if (recordedInputsHash(in.folder) == in.key.hex()) {
    in.log("merge: cached");
    return {in.folder, in.key, true};
  }
  OutputFolder out(in.folder, in.key);
  std::map<std::pair<std::size_t, std::uint64_t>, CrowdInstanceResult> found;
  batch::CrowdStudyResult study;
  for (std::size_t j = 0; j < shards; ++j) {
    const fs::path folder = crowdShardFolder(in, j, shards);
    const fs::path manifest_file = folder / "manifest.json";
    const json manifest = readShardJson(manifest_file);
    requireExpectedShard(manifest, manifest_file,
                         {kShardFormat, studyName(in), "study_inputs_hash", in.key,
                          shardInputsHash(in, j, shards, seedsOf(in, j, shards)), j, shards});
    const fs::path instances_file = folder / "instances.json";
    try {
      for (const json& i : readShardJson(instances_file)) {
        CrowdInstanceResult r;
        r.size = i.at("size").get<std::size_t>();
        r.seed = i.at("seed").get<std::uint64_t>();
        r.stats = statsFrom(i.at("stats"));
        for (const json& run : i.at("runs")) r.runs.push_back(runFrom(run));
        for (const json& name : i.at("labels")) {
          const fs::path file = folder / name.get<std::string>();
          batch::LabelFile l = batch::parseLabels(readBytes(file), file.string());
          r.labels.push_back({std::move(l.info), std::move(l.labels)});
        }
        found[{r.size, r.seed}] = std::move(r);
      }
    } catch (const json::exception& e) {
      throw InputError(instances_file.string() + ": instances: malformed (" + e.what() + ")");
    }
    const json& results = manifest.at("results");
    study.summary.runs += results.value("runs", std::size_t{0});
    study.summary.solved += results.value("solved", std::size_t{0});
    study.summary.envelope_seconds += results.value("envelope_seconds", 0.0);
    study.summary.seconds += results.value("seconds", 0.0);
  }
  // The whole study's order: sizes × seeds.
  for (const std::size_t size : in.settings.sizes)
    for (const std::uint64_t seed : in.settings.seeds) {
      const auto it = found.find({size, seed});
      if (it == found.end())
        throw InputError(in.folder.string() + ": instances: no shard holds the crowd of " +
                         std::to_string(size) + " people of seed " + std::to_string(seed));
      study.instances.push_back(std::move(it->second));
    }
  study.summary.instances = study.instances.size();
  batch::writeCrowdStudyFolder(out, study, in.environment, in.environment_file, in.group,
                               in.roadmap, in.settings, in.manifest);
  out.commit();
  in.log("merged " + std::to_string(shards) + " shards, " +
         std::to_string(study.summary.instances) + " crowds, " +
         std::to_string(study.summary.solved) + "/" + std::to_string(study.summary.runs) +
         " solved");
  return {in.folder, in.key, false};
}

}  // namespace privmap::workflow
