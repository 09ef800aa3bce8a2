#pragma once
// Bad input raised at a loader's border: the message already names the file and the field.

#include <stdexcept>
#include <string>

namespace privmap {

/// A user-facing error in an input file or argument. what() is one line of the form
/// "<file>: <field or line>: <what was expected and what was found>".
class InputError : public std::runtime_error {
 public:
  /// Messages quote what a file holds, which may be any bytes: control characters (a newline
  /// in a quoted name, a tab) are written as escapes (\n, \t, \x01), so what() stays one line.
  explicit InputError(const std::string& message);
  explicit InputError(const char* message) : InputError(std::string(message)) {}
};

}  // namespace privmap
