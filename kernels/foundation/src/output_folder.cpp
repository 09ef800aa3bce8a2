#include "privmap/foundation/output_folder.hpp"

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
    : destination_(std::move(destination)) {
  std::error_code ec;
  if (fs::exists(destination_, ec)) {
    if (!fs::is_directory(destination_, ec))
      throw InputError(destination_.string() + ": exists and is not a folder");
    const std::string recorded = recordedInputsHash(destination_);
    if (recorded.empty() && !fs::is_empty(destination_, ec))
      throw InputError(destination_.string() +
                       ": exists and is not a privmap output folder (no manifest.json with an "
                       "inputs_hash); choose another output folder");
    if (!recorded.empty() && recorded != inputs_hash.hex())
      throw InputError(destination_.string() + ": holds results of other inputs (inputs_hash " +
                       recorded + ", this run " + inputs_hash.hex() +
                       "); choose another output folder or remove it");
  }
  const fs::path parent = destination_.has_parent_path() ? destination_.parent_path() : ".";
  fs::create_directories(parent, ec);
  std::string name = ".";
  name += destination_.filename().string();
  name += ".partial-XXXXXX";
  std::string pattern = (parent / name).string();
  if (!::mkdtemp(pattern.data()))
    throw std::runtime_error(
        destination_.string() +
        ": cannot create a temporary folder beside it: " + std::strerror(errno));
  temporary_ = pattern;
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
  std::error_code ec;
  // The previous folder (same inputs, checked on construction) goes aside first, so a failed
  // rename leaves it in place.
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
  if (!previous.empty()) fs::remove_all(previous, ec);
}

}  // namespace privmap
