#pragma once
// Little-endian binary files that later stages can trust: a writer that appends values and
// arrays, a bounds-checked reader whose every failure is a one-line InputError naming the field,
// and the closing checks every privmap file shares (size recorded in the header, XXH3-128
// checksum of every byte before the last 16).
//
// Values are written in the host's byte order; privmap only runs on little-endian machines
// (static_assert below), so files are portable between them.

#include <bit>
#include <cstdint>
#include <cstring>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "privmap/foundation/content_hash.hpp"
#include "privmap/foundation/input_error.hpp"

namespace privmap {

static_assert(std::endian::native == std::endian::little, "privmap files are little-endian");

inline constexpr std::size_t kChecksumBytes = 16;

inline std::size_t padded8(std::size_t n) noexcept { return (n + 7) & ~std::size_t{7}; }

class BinaryWriter {
 public:
  template <class T>
  void put(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    out_.append(reinterpret_cast<const char*>(&v), sizeof(T));
  }
  template <class T>
  void putArray(std::span<const T> v) {
    out_.append(reinterpret_cast<const char*>(v.data()), v.size_bytes());
  }
  template <class T>
  void putArray(const std::vector<T>& v) {
    putArray(std::span<const T>(v));
  }
  void putHash(const ContentHash& h) {
    const auto b = h.bytes();
    out_.append(reinterpret_cast<const char*>(b.data()), b.size());
  }
  void putString(const std::string& s) {
    put(static_cast<std::uint32_t>(s.size()));
    out_.append(s);
  }
  void pad8() { out_.append(padded8(out_.size()) - out_.size(), '\0'); }
  /// Appends the checksum of everything written so far: the file is complete.
  void putChecksum() { putHash(hashBytes(out_)); }
  std::string& bytes() { return out_; }

 private:
  std::string out_;
};

class BinaryReader {
 public:
  /// `label` names the file in every error (kept by reference: it must outlive the reader).
  BinaryReader(std::string_view bytes, const std::string& label) : bytes_(bytes), label_(label) {}

  [[noreturn]] void fail(const std::string& field, const std::string& problem) const {
    throw InputError(label_ + ": " + field + ": " + problem);
  }
  void need(std::size_t n, const char* field) const {
    if (pos_ + n > limit_) fail(field, "runs past the end of its section (the file is corrupt)");
  }
  template <class T>
  T get(const char* field) {
    need(sizeof(T), field);
    T v;
    std::memcpy(&v, bytes_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return v;
  }
  template <class T>
  std::vector<T> getArray(std::size_t count, const char* field) {
    if (count > (limit_ - pos_) / sizeof(T))
      fail(field, "runs past the end of its section (the file is corrupt)");
    std::vector<T> v(count);
    if (count) std::memcpy(v.data(), bytes_.data() + pos_, count * sizeof(T));
    pos_ += count * sizeof(T);
    return v;
  }
  ContentHash getHash(const char* field) {
    std::uint8_t b[16];
    for (auto& x : b) x = get<std::uint8_t>(field);
    return ContentHash::fromBytes(std::span<const std::uint8_t, 16>(b));
  }
  std::string getString(const char* field) {
    const auto n = get<std::uint32_t>(field);
    need(n, field);
    std::string s(bytes_.substr(pos_, n));
    pos_ += n;
    return s;
  }

  /// The checks before any section is read: the file starts with `magic` (a file of another
  /// kind is named as such, `kind` e.g. "roadmap"), is at least `header_bytes` long.
  void requireMagic(std::string_view magic, std::size_t header_bytes, const char* kind) const;
  /// The header's recorded size equals the file's, and the trailing checksum holds. Returns
  /// the checksum: the file's identity.
  ContentHash requireSizeAndChecksum(std::uint64_t total) const;

  void seek(std::size_t pos) { pos_ = pos; }
  void limit(std::size_t end) { limit_ = end; }
  std::size_t pos() const { return pos_; }

 private:
  std::string_view bytes_;
  const std::string& label_;
  std::size_t pos_ = 0;
  std::size_t limit_ = std::string_view::npos;
};

}  // namespace privmap
