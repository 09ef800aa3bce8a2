#pragma once
// What every fuzz target shares: the rule that an InputError is a normal outcome, a folder in
// which an input file finds the files it names, and resealing a binary file's checksum.
//
// A target gives its bytes to one loader. The loader may accept them or throw InputError with
// a one-line message; anything else (another exception, a crash, a sanitizer report, a hang)
// is a finding, which libFuzzer reports and saves.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <string_view>

namespace privmap::fuzz {

/// Runs `load`. An InputError whose message is one non-empty line returns normally; a message
/// that is empty or spans lines aborts (a finding: users get one line per error). Any other
/// exception leaves the call, and libFuzzer reports it as uncaught.
void acceptInputErrors(const std::function<void()>& load);

/// A folder of this process under the temp dir, removed at exit, in which the shipped files an
/// input may name are linked where the shipped scenes and experiments expect them:
///   scenes/ (the shipped scenes folder), robots/ and assets/ (the scenes' robot and human),
///   two_link.yaml, two_link.urdf and tiny_scene.yaml (the tests' tiny robot and scene).
/// So a scene written at the top finds robots/fetch.yaml, and an experiment written in
/// experiments/ finds ../scenes/manipulation_1.yaml.
const std::filesystem::path& workFolder();

/// Writes the bytes to `relative` inside workFolder() (replacing it) and returns the path.
std::filesystem::path writeInput(const std::string& relative, const std::uint8_t* data,
                                 std::size_t size);

/// The bytes as a privmap binary file whose header is `header_bytes` long and ends with the
/// u64 total size: the size set to the actual length plus the checksum, and the checksum
/// (XXH3-128 of everything before it) appended. A corrupted file is refused at the checksum;
/// resealed, the same corruption reaches the checks behind it, as a forged file would.
std::string resealed(std::string_view bytes, std::size_t header_bytes);

}  // namespace privmap::fuzz
