#pragma once
// A progress bar on stderr for long stages.
//
// On a terminal it redraws one line in place (bar, count, elapsed, ETA) at most every 0.1 s;
// otherwise (a log file, CI) it prints a plain line as each tenth of the work completes; with
// quiet it prints nothing. tick() may be called from any number of TBB tasks at once.

#include <atomic>
#include <chrono>
#include <cstdint>
#include <iosfwd>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include "privmap/foundation/progress.hpp"

namespace privmap::batch {

class ProgressBar {
 public:
  struct Options {
    bool quiet = false;
    std::ostream* out = nullptr;   ///< default std::cerr
    std::optional<bool> terminal;  ///< default: whether stderr is a TTY
  };

  ProgressBar(std::string label, std::uint64_t total, bool quiet = false);
  ProgressBar(std::string label, std::uint64_t total, Options options);
  ~ProgressBar();
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

  /// Thread-safe: adds `n` units of work done.
  void tick(std::uint64_t n = 1) noexcept;
  /// Draws the final state and ends the line. Idempotent; the destructor calls it.
  void finish() noexcept;

  std::uint64_t done() const noexcept { return done_.load(std::memory_order_relaxed); }

 private:
  void draw(std::uint64_t done) noexcept;

  std::string label_;
  std::uint64_t total_;
  bool quiet_, terminal_;
  std::ostream* out_;
  std::chrono::steady_clock::time_point start_;
  std::atomic<std::uint64_t> done_{0};
  std::atomic<std::int64_t> next_draw_ns_{0};   ///< terminal: earliest time of the next redraw
  std::atomic<std::uint64_t> next_line_at_{0};  ///< plain: the count at which the next line prints
  std::mutex draw_mutex_;
  bool finished_ = false;
};

/// Stage callbacks that show one ProgressBar per phase (none when quiet) and cancel the stage
/// after Ctrl-C (interrupt.hpp).
Progress progressBars(bool quiet, ProgressBar::Options options = {});

}  // namespace privmap::batch
