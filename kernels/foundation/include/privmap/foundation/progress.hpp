#pragma once
// How a long stage reports progress and learns that it should stop.
//
// Library calls take a `const Progress&` and never print: the command line turns the callbacks
// into progress bars on stderr, a Python binding or a GUI into whatever it shows. Every member
// may be left empty. `advance` and `cancelled` may be called from several worker threads at
// once; `begin` and `end` come from the calling thread, one pair per phase.

#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string_view>

namespace privmap {

/// Thrown by a stage that saw Progress::cancelled() answer true. It leaves no partial output.
class Cancelled : public std::runtime_error {
 public:
  Cancelled() : std::runtime_error("cancelled") {}
};

struct Progress {
  std::function<void(std::string_view phase, std::uint64_t total)> begin;
  std::function<void(std::uint64_t amount)> advance;
  std::function<void()> end;
  /// Polled between chunks of work; true makes the stage throw Cancelled.
  std::function<bool()> cancelled;

  void start(std::string_view phase, std::uint64_t total) const {
    if (begin) begin(phase, total);
  }
  void step(std::uint64_t amount = 1) const {
    if (advance) advance(amount);
  }
  void finish() const {
    if (end) end();
  }
  /// Throws Cancelled when the caller asked the stage to stop.
  void throwIfCancelled() const {
    if (cancelled && cancelled()) throw Cancelled();
  }
};

}  // namespace privmap
