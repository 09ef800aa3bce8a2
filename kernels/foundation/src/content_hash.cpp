#include "privmap/foundation/content_hash.hpp"

#include <xxhash.h>

#include <bit>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <vector>

namespace privmap {

static_assert(std::endian::native == std::endian::little, "privmap files are little-endian");

namespace {

enum Tag : std::uint8_t { kBytes = 1, kU64 = 2, kF64 = 3, kF64s = 4, kHash = 5, kFile = 6 };

void freeState(XXH3_state_s* s) { XXH3_freeState(s); }

}  // namespace

std::string ContentHash::hex() const {
  char text[33];
  std::snprintf(text, sizeof text, "%016llx%016llx", static_cast<unsigned long long>(high),
                static_cast<unsigned long long>(low));
  return text;
}

std::array<std::uint8_t, 16> ContentHash::bytes() const noexcept {
  std::array<std::uint8_t, 16> out{};
  std::memcpy(out.data(), &low, 8);
  std::memcpy(out.data() + 8, &high, 8);
  return out;
}

ContentHash ContentHash::fromBytes(std::span<const std::uint8_t, 16> bytes) noexcept {
  ContentHash h;
  std::memcpy(&h.low, bytes.data(), 8);
  std::memcpy(&h.high, bytes.data() + 8, 8);
  return h;
}

ContentHash hashBytes(std::string_view bytes) noexcept {
  const XXH128_hash_t h = XXH3_128bits(bytes.data(), bytes.size());
  return {h.high64, h.low64};
}

Hasher::Hasher() : state_(XXH3_createState(), &freeState) {
  if (!state_) throw std::bad_alloc();
  XXH3_128bits_reset(state_.get());
}

Hasher::~Hasher() = default;

void Hasher::raw(const void* data, std::size_t size) noexcept {
  XXH3_128bits_update(state_.get(), data, size);
}

Hasher& Hasher::bytes(std::string_view data) {
  const std::uint8_t tag = kBytes;
  const std::uint64_t n = data.size();
  raw(&tag, 1);
  raw(&n, 8);
  raw(data.data(), data.size());
  return *this;
}

Hasher& Hasher::u64(std::uint64_t v) {
  const std::uint8_t tag = kU64;
  raw(&tag, 1);
  raw(&v, 8);
  return *this;
}

Hasher& Hasher::f64(double v) {
  const std::uint8_t tag = kF64;
  raw(&tag, 1);
  raw(&v, 8);
  return *this;
}

Hasher& Hasher::f64s(std::span<const double> values) {
  const std::uint8_t tag = kF64s;
  const std::uint64_t n = values.size();
  raw(&tag, 1);
  raw(&n, 8);
  raw(values.data(), values.size_bytes());
  return *this;
}

Hasher& Hasher::hash(const ContentHash& h) {
  const std::uint8_t tag = kHash;
  raw(&tag, 1);
  raw(&h.low, 8);
  raw(&h.high, 8);
  return *this;
}

Hasher& Hasher::fileBytes(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error(file.string() + ": cannot read the file to hash it");
  const std::uint8_t tag = kFile;
  raw(&tag, 1);
  std::vector<char> buffer(1 << 16);
  std::uint64_t total = 0;
  while (in) {
    in.read(buffer.data(), static_cast<std::streamsize>(buffer.size()));
    const auto n = static_cast<std::size_t>(in.gcount());
    raw(buffer.data(), n);
    total += n;
  }
  if (in.bad()) throw std::runtime_error(file.string() + ": read error while hashing");
  raw(&total, 8);
  return *this;
}

ContentHash Hasher::digest() const noexcept {
  const XXH128_hash_t h = XXH3_128bits_digest(state_.get());
  return {h.high64, h.low64};
}

}  // namespace privmap
