#pragma once
// An output folder that appears whole or not at all, and never replaces another's results.
//
// Files are written into a temporary folder beside the destination; commit() renames it into
// place. A folder that already exists is replaced only when its manifest.json records the same
// "inputs_hash" (the same computation, redone); any other existing folder is refused with an
// InputError, so results computed from other inputs are never overwritten. If the work fails
// before commit(), the temporary folder is removed and the destination is untouched.
//
// Concurrent writers: the destination's parent folder is locked (FolderLock) while a writer
// checks the destination, creates its temporary folder and commits, and each writer holds a
// lock on its own temporary folder while it works. So a second writer of other inputs into the
// same destination is refused (on construction, or at commit() when the first committed while
// both worked) and never silently replaces the first; and a temporary folder left by a killed
// writer (no lock) is removed by the next writer of that destination.

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "privmap/foundation/content_hash.hpp"
#include "privmap/foundation/folder_lock.hpp"

namespace privmap {

class OutputFolder {
 public:
  /// Checks the destination (InputError when it holds other results) and creates the
  /// temporary folder. `inputs_hash` identifies what the folder's contents are computed from.
  OutputFolder(std::filesystem::path destination, const ContentHash& inputs_hash);
  ~OutputFolder();
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;

  /// Writes one file of the folder (into the temporary folder until commit()); `name` may hold
  /// subfolders ("labels/a.labels").
  void write(const std::string& name, std::string_view bytes) const;
  /// Moves the folder into place (replacing an earlier folder of the same inputs).
  void commit();

  const std::filesystem::path& destination() const noexcept { return destination_; }

 private:
  /// InputError when the destination holds results of other inputs.
  void requireReplaceable() const;

  std::filesystem::path destination_, temporary_;
  std::string inputs_hash_;
  std::optional<FolderLock> temporary_lock_;
  bool committed_ = false;
};

/// The "inputs_hash" of DIR/manifest.json, empty when the folder, the file or the field is
/// missing or unreadable.
std::string recordedInputsHash(const std::filesystem::path& folder);

}  // namespace privmap
