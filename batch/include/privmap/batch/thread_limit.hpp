#pragma once
// The thread count a stage asked for ("0: all cores"), held for the stage's lifetime as TBB's
// parallelism limit.

#include <tbb/global_control.h>
#include <tbb/info.h>

#include <cstddef>

namespace privmap::batch {

class ThreadLimit {
 public:
  /// threads = 0: every core TBB sees.
  explicit ThreadLimit(std::size_t threads)
      : count_(threads ? threads : static_cast<std::size_t>(tbb::info::default_concurrency())),
        limit_(tbb::global_control::max_allowed_parallelism, count_) {}

  std::size_t count() const noexcept { return count_; }

 private:
  std::size_t count_;
  tbb::global_control limit_;
};

}  // namespace privmap::batch
