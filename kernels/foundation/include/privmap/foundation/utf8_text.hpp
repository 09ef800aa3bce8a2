#pragma once
// Text read from input files that ends up in outputs: CSV column names (`seen:<name>`), JSON
// keys and messages. It must be well-formed UTF-8 (JSON writers refuse anything else), and a
// name must be something a reader can see and tell apart from others.

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace privmap {

/// Offset of the first byte that does not start or continue a well-formed UTF-8 sequence
/// (RFC 3629: no overlong forms, no surrogates, nothing above U+10FFFF); nullopt when the
/// whole text is well-formed.
std::optional<std::size_t> firstInvalidUtf8(std::string_view text) noexcept;

/// What is wrong with `text` as UTF-8, e.g. "is not valid UTF-8 (byte 0xe9 at offset 3)", or
/// an empty string when nothing is.
std::string utf8Problem(std::string_view text);

/// What is wrong with `name` as the name of something in the outputs: empty, not UTF-8, or
/// holding a control character (C0, DEL or C1, which break one-line messages and tables).
/// Empty when it is a fine name.
std::string nameProblem(std::string_view name);

}  // namespace privmap
