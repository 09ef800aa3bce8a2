#include "privmap/workflow/sweep_shard.hpp"

#include <nlohmann/json.hpp>

#include "privmap/experiment/run_manifest.hpp"
#include "privmap/experiment/sweep_folder.hpp"
#include "privmap/foundation/input_error.hpp"
#include "privmap/foundation/output_folder.hpp"
#include "privmap/workflow/workflow_plan.hpp"
#include "shard_files.hpp"

namespace privmap::workflow {

namespace fs = std::filesystem;
using batch::PathRecord;
using nlohmann::json;

namespace {

constexpr const char* kShardFormat = "privmap-sweep-shard";

ContentHash shardInputsHash(const batch::SweepStageInputs& in, std::size_t shard,
                            std::size_t shards, const ShardRange& range) {
  Hasher h;
  h.string("privmap sweep shard v1").hash(in.inputs.inputs).u64(shard).u64(shards);
  h.u64(range.first).u64(range.size);
  return h.digest();
}

ShardRange rangeOf(const batch::SweepStageInputs& in, std::size_t shard, std::size_t shards) {
  return shardRange(in.options.queries, shard, shards);
}

/// A record as one row: solved, cost, length, violation, exposure, seen per region, vertices,
/// edges, start link, goal link, search seconds, vertices settled.
json recordJson(const PathRecord& r) {
  json seen = json::array();
  for (const double s : r.seen) seen.push_back(bits(s));
  return json::array({r.solved, bits(r.cost), bits(r.length), bits(r.violation), bits(r.exposure),
                      std::move(seen), r.vertices, r.edges, r.start_link, r.goal_link,
                      bits(r.search_seconds), r.settled});
}

PathRecord recordFrom(const json& j) {
  PathRecord r;
  r.solved = j.at(0).get<bool>();
  r.cost = fromBits(j.at(1));
  r.length = fromBits(j.at(2));
  r.violation = fromBits(j.at(3));
  r.exposure = fromBits(j.at(4));
  for (const json& s : j.at(5)) r.seen.push_back(fromBits(s));
  r.vertices = j.at(6).get<std::vector<std::uint32_t>>();
  r.edges = j.at(7).get<std::vector<std::uint32_t>>();
  r.start_link = j.at(8).get<std::uint32_t>();
  r.goal_link = j.at(9).get<std::uint32_t>();
  r.search_seconds = fromBits(j.at(10));
  r.settled = j.at(11).get<std::size_t>();
  return r;
}

json recordsJson(const std::vector<PathRecord>& records) {
  json out = json::array();
  for (const PathRecord& r : records) out.push_back(recordJson(r));
  return out;
}

}  // namespace

fs::path sweepShardFolder(const batch::SweepStageInputs& in, std::size_t shard,
                          std::size_t shards) {
  return shardFolder(in.root, "sweep", in.study, in.inputs.inputs, shard, shards);
}

batch::RunStageOutput runSweepShard(const batch::SweepStageInputs& in, std::size_t shard,
                                    std::size_t shards) {
  if (in.options.save_paths)
    throw InputError(in.options.output.string() +
                     ": save_paths: a sweep that saves its paths is "
                     "not split into shards");
  const ShardRange range = rangeOf(in, shard, shards);
  const ContentHash inputs = shardInputsHash(in, shard, shards, range);
  const fs::path folder = sweepShardFolder(in, shard, shards);
  const std::string what = "shard " + std::to_string(shard + 1) + "/" + std::to_string(shards);
  if (recordedInputsHash(folder) == inputs.hex()) {
    in.log(what + ": cached");
    return {folder, inputs, true};
  }
  OutputFolder out(folder, inputs);
  batch::SweepSettings settings = in.options;
  settings.first_query = range.first;
  settings.query_count = range.size;
  const batch::SweepRun run = batch::runSweepStage(
      in.inputs.scene, in.inputs.roadmap, in.inputs.labels, settings, in.progress, in.names);
  const batch::SweepResult& r = run.result;
  out.write("records.json", json{{"queries", r.queries},
                                 {"ends_in_view", r.ends_in_view},
                                 {"records", recordsJson(r.records)},
                                 {"agnostic", recordsJson(r.agnostic)}}
                                    .dump() +
                                "\n");
  json manifest = batch::manifestHeader(kShardFormat, 1);
  manifest.update({{"inputs_hash", inputs.hex()},
                   {"study", in.study},
                   {"sweep_inputs_hash", in.inputs.inputs.hex()},
                   {"shard", shard + 1},
                   {"shards", shards},
                   {"first_query", range.first},
                   {"queries", range.size},
                   {"results",
                    {{"solved", run.solved},
                     {"unattached_queries", run.unattached},
                     {"query_seconds", run.query_seconds},
                     {"search_seconds", r.seconds}}}});
  out.write("manifest.json", manifest.dump(2) + "\n");
  out.commit();
  in.log(what + ": queries " + std::to_string(range.first) + "-" +
         std::to_string(range.first + range.size - 1) + ", " + batch::describeSweep(run));
  return {folder, inputs, false};
}

batch::RunStageOutput mergeSweepShards(const batch::SweepStageInputs& in, std::size_t shards) {
  const fs::path& destination = in.options.output;
  if (recordedInputsHash(destination) == in.inputs.inputs.hex()) {
    in.log("merge: cached");
    return {destination, in.inputs.inputs, true};
  }
  OutputFolder out(destination, in.inputs.inputs);
  batch::SweepRun run;
  run.result.weights = in.options.weights;
  for (std::size_t j = 0; j < shards; ++j) {
    const fs::path folder = sweepShardFolder(in, j, shards);
    const fs::path manifest_file = folder / "manifest.json";
    const json manifest = readShardJson(manifest_file);
    requireExpectedShard(manifest, manifest_file,
                         {kShardFormat, in.study, "sweep_inputs_hash", in.inputs.inputs,
                          shardInputsHash(in, j, shards, rangeOf(in, j, shards)), j, shards});
    const fs::path records_file = folder / "records.json";
    try {
      const json records = readShardJson(records_file);
      run.result.queries += records.at("queries").get<std::size_t>();
      for (const json& e : records.at("ends_in_view"))
        run.result.ends_in_view.push_back(e.get<std::uint8_t>());
      for (const json& r : records.at("records")) run.result.records.push_back(recordFrom(r));
      for (const json& r : records.at("agnostic")) run.result.agnostic.push_back(recordFrom(r));
      const json& results = manifest.at("results");
      run.solved += results.at("solved").get<std::size_t>();
      run.unattached += results.at("unattached_queries").get<std::size_t>();
      run.query_seconds += results.at("query_seconds").get<double>();
      run.result.seconds += results.at("search_seconds").get<double>();
    } catch (const json::exception& e) {
      throw InputError(records_file.string() + ": records: malformed (" + e.what() + ")");
    }
  }
  const std::size_t weights = run.result.weights.size();
  if (run.result.queries != in.options.queries ||
      run.result.records.size() != run.result.queries * weights ||
      run.result.agnostic.size() != run.result.queries ||
      run.result.ends_in_view.size() != run.result.queries)
    throw InputError(destination.string() + ": records: the shards hold " +
                     std::to_string(run.result.queries) + " queries, not the sweep's " +
                     std::to_string(in.options.queries));
  batch::writeSweepFolder(out, run, in.options, in.inputs);
  out.commit();
  in.log("merged " + std::to_string(shards) + " shards, " + std::to_string(run.solved) + "/" +
         std::to_string(run.result.queries * weights) + " solved");
  return {destination, in.inputs.inputs, false};
}

}  // namespace privmap::workflow
