#pragma once
// Atomic file writes: a temporary file in the same folder, fsync, rename. A reader sees the
// old file or the whole new one, never a part.

#include <filesystem>
#include <string_view>

namespace privmap::batch {

/// Writes `bytes` to `path` atomically. Throws std::runtime_error naming the path on failure.
void writeFileAtomically(const std::filesystem::path& path, std::string_view bytes);

}  // namespace privmap::batch
