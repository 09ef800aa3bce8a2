#include "privmap/foundation/folder_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>

namespace privmap {

namespace {

int openFolder(const std::filesystem::path& folder) {
  const int fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0)
    throw std::runtime_error(folder.string() +
                             ": cannot open the folder to lock it: " + std::strerror(errno));
  return fd;
}

/// flock(fd, operation), retried when a signal interrupts the wait.
int lock(int fd, int operation) {
  int result;
  do result = ::flock(fd, operation);
  while (result != 0 && errno == EINTR);
  return result;
}

}  // namespace

FolderLock FolderLock::exclusive(const std::filesystem::path& folder) {
  const int fd = openFolder(folder);
  if (lock(fd, LOCK_EX) != 0) {
    const std::string reason = std::strerror(errno);
    ::close(fd);
    throw std::runtime_error(folder.string() + ": cannot lock the folder: " + reason);
  }
  return FolderLock(fd);
}

std::optional<FolderLock> FolderLock::tryExclusive(const std::filesystem::path& folder) {
  const int fd = openFolder(folder);
  if (lock(fd, LOCK_EX | LOCK_NB) == 0) return FolderLock(fd);
  const int error = errno;
  ::close(fd);
  if (error == EWOULDBLOCK) return std::nullopt;
  throw std::runtime_error(folder.string() + ": cannot lock the folder: " + std::strerror(error));
}

FolderLock& FolderLock::operator=(FolderLock&& other) noexcept {
  if (this != &other) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = other.fd_;
    other.fd_ = -1;
  }
  return *this;
}

FolderLock::~FolderLock() {
  if (fd_ >= 0) ::close(fd_);  // closing the last descriptor releases the flock
}

}  // namespace privmap
