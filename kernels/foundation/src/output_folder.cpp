#include "privmap/foundation/output_folder.hpp"

#include <sys/stat.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "privmap/foundation/atomic_file.hpp"
#include "privmap/foundation/input_error.hpp"

namespace privmap {

namespace fs = std::filesystem;

namespace {

fs::path parentOf(const fs::path& destination) {
  return destination.has_parent_path() ? destination.parent_path() : fs::path(".");
}

/// ".<name>.partial-": the prefix of the destination's temporary folders.
std::string temporaryPrefix(const fs::path& destination) {
  // Appended rather than "." + name: GCC 12 warns falsely (-Wrestrict) on that operator+.
  std::string prefix = ".";
  prefix += destination.filename().string();
  prefix += ".partial-";
  return prefix;
}

/// Removes temporary folders of `destination` that no live writer holds (left by a killed one).
void removeAbandonedTemporaries(const fs::path& destination) {
  const std::string prefix = temporaryPrefix(destination);
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(parentOf(destination), ec)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind(prefix, 0) != 0 || !entry.is_directory(ec)) continue;
    try {
      if (FolderLock::tryExclusive(entry.path())) fs::remove_all(entry.path(), ec);
    } catch (const std::runtime_error&) {
      // A folder we cannot open is not ours to remove.
    }
  }
}

/// mkdtemp makes 0700 folders; results are shared as the user's umask says, like any file.
void applyUmask(const fs::path& folder) {
  const mode_t mask = ::umask(0);
  ::umask(mask);
  ::chmod(folder.c_str(), 0777 & ~mask);
}

}  // namespace

std::string recordedInputsHash(const fs::path& folder) {
  std::ifstream in(folder / "manifest.json");
  if (!in) return {};
  const auto manifest = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
  if (!manifest.is_object() || !manifest.contains("inputs_hash") ||
      !manifest["inputs_hash"].is_string())
    return {};
  return manifest["inputs_hash"].get<std::string>();
}

OutputFolder::OutputFolder(fs::path destination, const ContentHash& inputs_hash)
    : destination_(std::move(destination)), inputs_hash_(inputs_hash.hex()) {
  if (destination_.empty()) throw InputError("-o: the output folder's path is empty");
  const fs::path parent = parentOf(destination_);
  std::error_code ec;
  fs::create_directories(parent, ec);
  const FolderLock parent_lock = FolderLock::exclusive(parent);
  requireReplaceable();
  removeAbandonedTemporaries(destination_);
  std::string pattern = (parent / (temporaryPrefix(destination_) + "XXXXXX")).string();
  if (!::mkdtemp(pattern.data()))
    throw std::runtime_error(
        destination_.string() +
        ": cannot create a temporary folder beside it: " + std::strerror(errno));
  temporary_ = pattern;
  applyUmask(temporary_);
  temporary_lock_ = FolderLock::exclusive(temporary_);
}

void OutputFolder::requireReplaceable() const {
  std::error_code ec;
  if (!fs::exists(destination_, ec)) return;
  if (!fs::is_directory(destination_, ec))
    throw InputError(destination_.string() + ": exists and is not a folder");
  const std::string recorded = recordedInputsHash(destination_);
  if (recorded.empty() && !fs::is_empty(destination_, ec))
    throw InputError(destination_.string() +
                     ": exists and is not a privmap output folder (no manifest.json with an "
                     "inputs_hash); choose another output folder");
  if (!recorded.empty() && recorded != inputs_hash_)
    throw InputError(destination_.string() + ": holds results of other inputs (inputs_hash " +
                     recorded + ", this run " + inputs_hash_ +
                     "); choose another output folder or remove it");
}

OutputFolder::~OutputFolder() {
  if (committed_) return;
  std::error_code ec;
  fs::remove_all(temporary_, ec);
}

void OutputFolder::write(const std::string& name, std::string_view bytes) const {
  const fs::path file = temporary_ / name;
  fs::create_directories(file.parent_path());
  writeFileAtomically(file, bytes);
}

void OutputFolder::commit() {
  const FolderLock parent_lock = FolderLock::exclusive(parentOf(destination_));
  // Another writer may have committed since construction: never replace other inputs' results.
  requireReplaceable();
  std::error_code ec;
  // The previous folder (same inputs) goes aside first, so a failed rename leaves it in place.
  fs::path previous;
  if (fs::exists(destination_, ec)) {
    previous = temporary_;
    previous += ".previous";
    fs::rename(destination_, previous, ec);
    if (ec)
      throw std::runtime_error(destination_.string() + ": cannot move aside: " + ec.message());
  }
  fs::rename(temporary_, destination_, ec);
  if (ec) {
    if (!previous.empty()) fs::rename(previous, destination_, ec);
    throw std::runtime_error(destination_.string() + ": cannot move into place: " + ec.message());
  }
  committed_ = true;
  temporary_lock_.reset();
  if (!previous.empty()) fs::remove_all(previous, ec);
}

}  // namespace privmap
