#pragma once
// Whole files: atomic writes (a temporary file in the same folder, fsync, rename: a reader
// sees the old file or the whole new one, never a part) and checked whole-file reads.

#include <filesystem>
#include <string>
#include <string_view>

namespace privmap {

/// Writes `bytes` to `path` atomically. Throws std::runtime_error naming the path on failure.
void writeFileAtomically(const std::filesystem::path& path, std::string_view bytes);

/// The whole file's bytes. Throws InputError "<path>: cannot open the <kind> file: <reason>"
/// (or "is a folder") so a missing input is one clear line.
std::string readWholeFile(const std::filesystem::path& path, const char* kind);

}  // namespace privmap
