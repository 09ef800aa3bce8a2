#pragma once
// An exclusive advisory lock (flock) on a folder. The kernel drops it when the holder closes
// it or ends, however it ends, so a killed process never leaves a stale lock behind, and a
// folder whose lock can be taken has no live writer.

#include <filesystem>
#include <optional>

namespace privmap {

class FolderLock {
 public:
  /// Waits until the lock is free, then holds it.
  static FolderLock exclusive(const std::filesystem::path& folder);
  /// Holds the lock, or nullopt at once when another process (or FolderLock) holds it.
  static std::optional<FolderLock> tryExclusive(const std::filesystem::path& folder);

  FolderLock(FolderLock&& other) noexcept : fd_(other.fd_) { other.fd_ = -1; }
  FolderLock& operator=(FolderLock&& other) noexcept;
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;
  ~FolderLock();

 private:
  explicit FolderLock(int fd) noexcept : fd_(fd) {}
  int fd_ = -1;
};

}  // namespace privmap
