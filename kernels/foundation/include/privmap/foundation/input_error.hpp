#pragma once
// Bad input raised at a loader's border: the message already names the file and the field.

#include <stdexcept>
#include <string>

namespace privmap {

/// A user-facing error in an input file or argument. what() is one line of the form
/// "<file>: <field or line>: <what was expected and what was found>".
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace privmap
