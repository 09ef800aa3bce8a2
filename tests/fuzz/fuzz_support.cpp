#include "fuzz_support.hpp"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>

#include "privmap/foundation/binary_io.hpp"
#include "privmap/foundation/input_error.hpp"

namespace privmap::fuzz {

namespace {

/// The work folder and its links; the destructor removes it when the process exits normally.
class WorkFolder {
 public:
  WorkFolder() {
    path_ = std::filesystem::temp_directory_path() / ("privmap-fuzz-" + std::to_string(::getpid()));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_ / "experiments");
    const std::filesystem::path source = PRIVMAP_SOURCE_DIR, data = PRIVMAP_TEST_DATA_DIR;
    link(source / "scenes", "scenes");
    link(source / "scenes" / "robots", "robots");
    link(source / "scenes" / "assets", "assets");
    for (const char* name : {"two_link.yaml", "two_link.urdf", "tiny_scene.yaml"})
      link(data / name, name);
  }
  ~WorkFolder() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  const std::filesystem::path& path() const { return path_; }

 private:
  void link(const std::filesystem::path& target, const char* name) const {
    std::filesystem::create_symlink(target, path_ / name);
  }
  std::filesystem::path path_;
};

}  // namespace

void acceptInputErrors(const std::function<void()>& load) {
  try {
    load();
  } catch (const InputError& e) {
    const char* message = e.what();
    if (*message == '\0' || std::strchr(message, '\n') != nullptr) {
      std::fprintf(stderr, "fuzz: an InputError that is not one line: [%s]\n", message);
      std::abort();
    }
  }
}

const std::filesystem::path& workFolder() {
  static const WorkFolder folder;
  return folder.path();
}

std::filesystem::path writeInput(const std::string& relative, const std::uint8_t* data,
                                 std::size_t size) {
  const std::filesystem::path path = workFolder() / relative;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  out.close();
  if (!out) {
    std::fprintf(stderr, "fuzz: cannot write %s\n", path.c_str());
    std::abort();
  }
  return path;
}

std::string resealed(std::string_view bytes, std::size_t header_bytes) {
  std::string file(bytes);
  if (file.size() >= header_bytes) {
    const std::uint64_t total = file.size() + kChecksumBytes;
    std::memcpy(file.data() + header_bytes - sizeof total, &total, sizeof total);
  }
  BinaryWriter w;
  w.bytes() = std::move(file);
  w.putChecksum();
  return std::move(w.bytes());
}

}  // namespace privmap::fuzz
