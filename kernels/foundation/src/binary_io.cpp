#include "privmap/foundation/binary_io.hpp"

namespace privmap {

namespace {
std::string sizeText(std::uint64_t n) { return std::to_string(n) + " bytes"; }
}  // namespace

void BinaryReader::requireMagic(std::string_view magic, std::size_t header_bytes,
                                const char* kind) const {
  if (bytes_.size() < magic.size() || bytes_.substr(0, magic.size()) != magic)
    fail("magic", std::string("not a privmap ") + kind + " file (it does not start with \"" +
                      std::string(magic) + "\")");
  if (bytes_.size() < header_bytes)
    fail("header", "truncated: the file has " + sizeText(bytes_.size()) +
                       ", the header alone needs " + sizeText(header_bytes));
}

ContentHash BinaryReader::requireSizeAndChecksum(std::uint64_t total) const {
  if (bytes_.size() < total)
    fail("size", "truncated: the header says " + sizeText(total) + ", the file has " +
                     sizeText(bytes_.size()));
  if (bytes_.size() > total)
    fail("size", "the header says " + sizeText(total) + ", the file has " +
                     sizeText(bytes_.size()) + " (trailing bytes: the file is corrupt)");
  if (total < kChecksumBytes) fail("size", "too small to hold a checksum");
  const auto stored = ContentHash::fromBytes(std::span<const std::uint8_t, 16>(
      reinterpret_cast<const std::uint8_t*>(bytes_.data() + total - kChecksumBytes), 16));
  const ContentHash computed = hashBytes(bytes_.substr(0, total - kChecksumBytes));
  if (stored != computed)
    fail("checksum", "mismatch: the file is corrupt (stored " + stored.hex() + ", computed " +
                         computed.hex() + ")");
  return stored;
}

}  // namespace privmap
