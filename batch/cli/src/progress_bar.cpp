#include "privmap/cli/progress_bar.hpp"

#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <sstream>

#include "privmap/cli/interrupt.hpp"

namespace privmap::batch {

namespace {

using Clock = std::chrono::steady_clock;

std::string duration(double s) {
  char text[32];
  if (s < 60.0)
    std::snprintf(text, sizeof text, "%.1f s", s);
  else if (s < 3600.0)
    std::snprintf(text, sizeof text, "%dm%02ds", static_cast<int>(s) / 60,
                  static_cast<int>(s) % 60);
  else
    std::snprintf(text, sizeof text, "%dh%02dm", static_cast<int>(s) / 3600,
                  (static_cast<int>(s) / 60) % 60);
  return text;
}

}  // namespace

ProgressBar::ProgressBar(std::string label, std::uint64_t total, bool quiet)
    : ProgressBar(std::move(label), total, Options{quiet, nullptr, std::nullopt}) {}

ProgressBar::ProgressBar(std::string label, std::uint64_t total, Options options)
    : label_(std::move(label)),
      total_(total),
      quiet_(options.quiet),
      terminal_(options.terminal ? *options.terminal : ::isatty(STDERR_FILENO) == 1),
      out_(options.out ? options.out : &std::cerr),
      start_(Clock::now()) {
  next_line_at_ = total_ / 10 ? total_ / 10 : 1;
  if (!quiet_ && terminal_) draw(0);
}

ProgressBar::~ProgressBar() { finish(); }

void ProgressBar::tick(std::uint64_t n) noexcept {
  const std::uint64_t done = done_.fetch_add(n, std::memory_order_relaxed) + n;
  if (quiet_) return;
  if (terminal_) {
    const std::int64_t now =
        std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now() - start_).count();
    std::int64_t due = next_draw_ns_.load(std::memory_order_relaxed);
    if (now < due || !next_draw_ns_.compare_exchange_strong(due, now + 100'000'000)) return;
    draw(done);
  } else {
    std::uint64_t at = next_line_at_.load(std::memory_order_relaxed);
    if (done < at || done >= total_) return;  // the final line comes from finish()
    // Next tenth strictly above `done`.
    const std::uint64_t step = total_ / 10 ? total_ / 10 : 1;
    const std::uint64_t next = (done / step + 1) * step;
    if (!next_line_at_.compare_exchange_strong(at, next)) return;
    draw(done);
  }
}

void ProgressBar::finish() noexcept {
  std::lock_guard lock(draw_mutex_);
  if (finished_) return;
  finished_ = true;
  if (quiet_) return;
  const std::uint64_t done = done_.load();
  const double elapsed = std::chrono::duration<double>(Clock::now() - start_).count();
  try {
    std::ostringstream line;
    if (terminal_) line << '\r';
    line << label_ << ": " << done << '/' << total_ << " done in " << duration(elapsed);
    if (terminal_) line << "\033[K";
    line << '\n';
    *out_ << line.str() << std::flush;
  } catch (...) {
  }
}

void ProgressBar::draw(std::uint64_t done) noexcept {
  std::unique_lock lock(draw_mutex_, std::try_to_lock);
  if (!lock.owns_lock() || finished_) return;
  const double elapsed = std::chrono::duration<double>(Clock::now() - start_).count();
  const double fraction =
      total_ ? std::min(1.0, static_cast<double>(done) / static_cast<double>(total_)) : 1.0;
  const std::string eta = fraction > 0.0 ? duration(elapsed * (1.0 - fraction) / fraction) : "?";
  try {
    std::ostringstream line;
    if (terminal_) {
      constexpr int kWidth = 30;
      const int filled = static_cast<int>(fraction * kWidth);
      line << '\r' << label_ << " [" << std::string(filled, '#')
           << std::string(kWidth - filled, ' ') << "] " << static_cast<int>(fraction * 100.0)
           << "% " << done << '/' << total_ << "  " << duration(elapsed) << ", ETA " << eta
           << "\033[K";
    } else {
      line << label_ << ": " << static_cast<int>(fraction * 100.0) << "% (" << done << '/' << total_
           << "), " << duration(elapsed) << " elapsed, ETA " << eta << '\n';
    }
    *out_ << line.str() << std::flush;
  } catch (...) {
  }
}

Progress progressBars(bool quiet, ProgressBar::Options options) {
  Progress p;
  p.cancelled = interrupted;
  if (quiet) return p;
  auto current = std::make_shared<std::unique_ptr<ProgressBar>>();
  p.begin = [current, options](std::string_view phase, std::uint64_t total) {
    *current = std::make_unique<ProgressBar>(std::string(phase), total, options);
  };
  p.advance = [current](std::uint64_t n) {
    if (*current) (*current)->tick(n);
  };
  p.end = [current] { current->reset(); };
  return p;
}

}  // namespace privmap::batch
