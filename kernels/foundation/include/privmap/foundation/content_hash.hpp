#pragma once
// Content hashes (XXH3, 128 bits) that tie a stage's output to the inputs it came from.
//
// A ContentHash names content, not a file: two files with the same bytes hash alike. Hashers
// feed values in a fixed, little-endian layout, so a hash is the same on every run and thread.

#include <array>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>

struct XXH3_state_s;

namespace privmap {

struct ContentHash {
  std::uint64_t high = 0, low = 0;

  /// 32 lowercase hex digits, high word first.
  std::string hex() const;
  /// The 16 bytes as stored in files: low word, then high word, little-endian.
  std::array<std::uint8_t, 16> bytes() const noexcept;
  static ContentHash fromBytes(std::span<const std::uint8_t, 16> bytes) noexcept;

  friend bool operator==(const ContentHash&, const ContentHash&) = default;
};

/// The XXH3-128 hash of a byte range.
ContentHash hashBytes(std::string_view bytes) noexcept;

/// Incremental XXH3-128. Every update is framed by its kind and length, so ("ab", "c") and
/// ("a", "bc") hash differently.
class Hasher {
 public:
  Hasher();
  ~Hasher();
  Hasher(const Hasher&) = delete;
  Hasher& operator=(const Hasher&) = delete;

  Hasher& bytes(std::string_view data);
  Hasher& string(std::string_view text) { return bytes(text); }
  Hasher& u64(std::uint64_t v);
  Hasher& f64(double v);  ///< by bit pattern; -0.0 and 0.0 are distinct
  Hasher& f64s(std::span<const double> values);
  Hasher& hash(const ContentHash& h);
  /// The whole file's bytes. Throws std::runtime_error naming the file when it cannot be read.
  Hasher& fileBytes(const std::filesystem::path& file);

  ContentHash digest() const noexcept;

 private:
  void raw(const void* data, std::size_t size) noexcept;
  std::unique_ptr<XXH3_state_s, void (*)(XXH3_state_s*)> state_;
};

}  // namespace privmap
