#pragma once
// What crowd and sweep shards share: numbers kept by their bits, a shard folder's place, and
// the check that a shard folder is the one its merge expects.

#include <bit>
#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "privmap/foundation/content_hash.hpp"

namespace privmap::workflow {

/// Doubles travel by their bits, so that the merged tables are the bytes of the whole study's.
inline std::uint64_t bits(double v) { return std::bit_cast<std::uint64_t>(v); }
inline double fromBits(const nlohmann::json& v) {
  return std::bit_cast<double>(v.get<std::uint64_t>());
}

/// <root>/cache/<kind>-shards/<study>_<key16>/shard-<j+1>-of-<n>
std::filesystem::path shardFolder(const std::filesystem::path& root, const std::string& kind,
                                  const std::string& study, const ContentHash& study_key,
                                  std::size_t shard, std::size_t shards);

/// The JSON of a shard's file; InputError naming it when it is missing or not JSON.
nlohmann::json readShardJson(const std::filesystem::path& file);

/// What a merge expects of a shard's manifest.json.
struct ExpectedShard {
  std::string format;     ///< "privmap-crowd-shard", "privmap-sweep-shard"
  std::string study;      ///< the study's name
  std::string key_field;  ///< the field holding the study folder's inputs_hash
  ContentHash study_key;  ///< that hash
  ContentHash shard_key;  ///< the shard folder's own inputs_hash (its part of the work)
  std::size_t shard = 0, shards = 0;
};

/// InputError "<file>: <field>: …" unless `manifest` (read from `file`) is the shard expected:
/// of this study's inputs, this shard of this many, this part of the work.
void requireExpectedShard(const nlohmann::json& manifest, const std::filesystem::path& file,
                          const ExpectedShard& expected);

}  // namespace privmap::workflow
