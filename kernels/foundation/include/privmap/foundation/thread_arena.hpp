#pragma once
// Running one stage on a bounded number of threads.
//
// A stage's "threads = 0" means every core. The limit holds for that call only, through a
// tbb::task_arena of its own: a program that uses privmap as a library keeps its own TBB
// settings (a process-wide tbb::global_control would cap every other TBB user too).

#include <tbb/info.h>
#include <tbb/task_arena.h>

#include <cstddef>
#include <utility>

namespace privmap {

/// The thread count a stage runs with: `threads`, or every core TBB sees when it is 0.
inline std::size_t resolveThreads(std::size_t threads) noexcept {
  return threads ? threads : static_cast<std::size_t>(tbb::info::default_concurrency());
}

/// Runs f() inside a task arena of resolveThreads(threads) slots and returns its result; every
/// TBB algorithm f starts runs on at most that many threads.
template <class F>
decltype(auto) runWithThreads(std::size_t threads, F&& f) {
  tbb::task_arena arena(static_cast<int>(resolveThreads(threads)));
  return arena.execute(std::forward<F>(f));
}

}  // namespace privmap
