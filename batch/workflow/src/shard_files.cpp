#include "shard_files.hpp"

#include <fstream>

#include "privmap/foundation/input_error.hpp"

namespace privmap::workflow {

namespace fs = std::filesystem;
using nlohmann::json;

fs::path shardFolder(const fs::path& root, const std::string& kind, const std::string& study,
                     const ContentHash& study_key, std::size_t shard, std::size_t shards) {
  return root / "cache" / (kind + "-shards") / (study + "_" + study_key.hex().substr(0, 16)) /
         ("shard-" + std::to_string(shard + 1) + "-of-" + std::to_string(shards));
}

json readShardJson(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw InputError(file.string() + ": missing (the shard has not run, or was removed)");
  const json j = json::parse(in, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded()) throw InputError(file.string() + ": not JSON");
  return j;
}

void requireExpectedShard(const json& m, const fs::path& file, const ExpectedShard& e) {
  const auto field = [&](const std::string& name) { return file.string() + ": " + name + ": "; };
  if (!m.is_object() || m.value("format", "") != e.format)
    throw InputError(field("format") + "not a " + e.format);
  const std::string recorded = m.value(e.key_field, "");
  if (recorded != e.study_key.hex())
    throw InputError(field(e.key_field) + "a shard of study '" + m.value("study", "?") +
                     "' of other inputs (" + recorded.substr(0, 16) + "), not of study '" +
                     e.study + "' of this experiment (" + e.study_key.hex().substr(0, 16) + ")");
  const std::size_t shard = m.value("shard", std::size_t{0}), shards = m.value("shards", 0ul);
  if (shard != e.shard + 1 || shards != e.shards)
    throw InputError(field("shard") + "shard " + std::to_string(shard) + " of " +
                     std::to_string(shards) + ", expected " + std::to_string(e.shard + 1) + " of " +
                     std::to_string(e.shards));
  if (m.value("inputs_hash", "") != e.shard_key.hex())
    throw InputError(field("inputs_hash") + "not the work of shard " + std::to_string(e.shard + 1) +
                     " of " + std::to_string(e.shards));
}

}  // namespace privmap::workflow
