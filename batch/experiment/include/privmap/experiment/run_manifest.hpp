#pragma once
// What every output folder records about how it was made, beside the hashes of its inputs:
// the exact command, the git revision of this build, the library versions and the machine.

#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

namespace privmap::batch {

/// The revision this binary was built from ("<sha>", "<sha>-dirty" or "unknown"); generated at
/// build time by cmake/git_revision.cmake.
const char* gitRevision() noexcept;

/// {"git_revision", "compiler", "libraries": {"embree", "ompl", "tbb", "eigen", "assimp",
///  "nlohmann_json", "xxhash"}}
nlohmann::json buildInfo();

/// {"hostname", "cpu", "logical_cores", "os"}
nlohmann::json machineInfo();

/// The current time, UTC, ISO 8601 ("2026-12-12T03:04:05Z").
std::string utcNow();

/// What every manifest starts with: {"format", "version", "created": utcNow(), "build":
/// buildInfo(), "machine": machineInfo()}; each output adds its inputs, settings and results.
nlohmann::json manifestHeader(std::string_view format, int version);

}  // namespace privmap::batch
