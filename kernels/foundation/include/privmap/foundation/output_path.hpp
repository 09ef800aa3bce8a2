#pragma once
// Checks of an output path before any work: it is given, and writing it cannot destroy an
// input of the same command, however the two are spelled (symlinks, "./", hard links: the
// same device and inode are the same file).

#include <filesystem>
#include <initializer_list>
#include <string_view>

namespace privmap {

/// An input of a command, named as the user gave it ("--roadmap").
struct NamedInput {
  std::string_view option;
  const std::filesystem::path& path;
};

/// Throws InputError "<option>: …" when `output` is empty, is one of `inputs`, or (for an
/// output folder, which replaces what is there) holds one of them.
void requireSafeOutput(std::string_view option, const std::filesystem::path& output,
                       std::initializer_list<NamedInput> inputs);

}  // namespace privmap
