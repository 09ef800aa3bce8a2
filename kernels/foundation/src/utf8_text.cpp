#include "privmap/foundation/utf8_text.hpp"

#include <cstdint>
#include <cstdio>

namespace privmap {

namespace {

/// Length of the well-formed sequence starting at text[i], or 0 when there is none there.
std::size_t sequenceLength(std::string_view text, std::size_t i) noexcept {
  const auto byte = [&](std::size_t k) { return static_cast<std::uint8_t>(text[k]); };
  const std::uint8_t lead = byte(i);
  if (lead < 0x80) return 1;
  // The second byte's range depends on the lead (Unicode table 3-7): this is where overlong
  // forms, surrogates and code points above U+10FFFF are excluded.
  std::size_t length = 0;
  std::uint8_t low = 0x80, high = 0xBF;
  if (lead >= 0xC2 && lead <= 0xDF) {
    length = 2;
  } else if (lead >= 0xE0 && lead <= 0xEF) {
    length = 3;
    if (lead == 0xE0) low = 0xA0;
    if (lead == 0xED) high = 0x9F;
  } else if (lead >= 0xF0 && lead <= 0xF4) {
    length = 4;
    if (lead == 0xF0) low = 0x90;
    if (lead == 0xF4) high = 0x8F;
  } else {
    return 0;
  }
  if (i + length > text.size()) return 0;
  if (byte(i + 1) < low || byte(i + 1) > high) return 0;
  for (std::size_t k = 2; k < length; ++k)
    if (byte(i + k) < 0x80 || byte(i + k) > 0xBF) return 0;
  return length;
}

std::string hexByte(char c) {
  char text[8];
  std::snprintf(text, sizeof text, "0x%02x", static_cast<unsigned>(static_cast<std::uint8_t>(c)));
  return text;
}

}  // namespace

std::optional<std::size_t> firstInvalidUtf8(std::string_view text) noexcept {
  for (std::size_t i = 0; i < text.size();) {
    const std::size_t n = sequenceLength(text, i);
    if (n == 0) return i;
    i += n;
  }
  return std::nullopt;
}

std::string utf8Problem(std::string_view text) {
  const auto bad = firstInvalidUtf8(text);
  if (!bad) return {};
  return "is not valid UTF-8 (byte " + hexByte(text[*bad]) + " at offset " + std::to_string(*bad) +
         "; save the file as UTF-8)";
}

std::string nameProblem(std::string_view name) {
  if (name.empty()) return "is empty";
  if (std::string problem = utf8Problem(name); !problem.empty()) return problem;
  for (std::size_t i = 0; i < name.size(); ++i) {
    const auto c = static_cast<std::uint8_t>(name[i]);
    // C1 controls U+0080..U+009F are encoded as 0xC2 0x80..0x9F.
    const bool c1 =
        c == 0xC2 && i + 1 < name.size() && static_cast<std::uint8_t>(name[i + 1]) <= 0x9F;
    if (c < 0x20 || c == 0x7F || c1) {
      char code[16];
      std::snprintf(code, sizeof code, "U+%04X",
                    c1 ? static_cast<unsigned>(static_cast<std::uint8_t>(name[i + 1])) : c);
      return std::string("holds the control character ") + code + " at offset " + std::to_string(i);
    }
  }
  return {};
}

}  // namespace privmap
