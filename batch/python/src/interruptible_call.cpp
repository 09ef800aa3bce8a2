#include "interruptible_call.hpp"

#include <atomic>
#include <chrono>
#include <cstdint>
#include <future>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace py = pybind11;

namespace privmap::python {

namespace {

struct PhaseReport {
  std::string phase;
  std::uint64_t done = 0, total = 0;
};

/// What the stage's Progress callbacks (any worker thread) leave for the calling thread.
struct SharedProgress {
  std::mutex mutex;
  std::string phase;
  std::uint64_t total = 0;
  bool running = false;
  std::vector<PhaseReport> ended;  ///< phases finished since the last report
  std::atomic<std::uint64_t> done{0};
  std::atomic<bool> cancel{false};

  Progress callbacks() {
    Progress p;
    p.begin = [this](std::string_view name, std::uint64_t count) {
      std::lock_guard lock(mutex);
      if (running) ended.push_back({phase, done.load(), total});
      phase = std::string(name);
      total = count;
      done.store(0);
      running = true;
    };
    p.advance = [this](std::uint64_t amount) { done.fetch_add(amount, std::memory_order_relaxed); };
    p.end = [this] {
      std::lock_guard lock(mutex);
      if (running) ended.push_back({phase, done.load(), total});
      running = false;
    };
    p.cancelled = [this] { return cancel.load(std::memory_order_relaxed); };
    return p;
  }

  /// Calls `callback` for every phase that ended and, unless `final`, the running one.
  void report(const py::object& callback, bool final) {
    std::vector<PhaseReport> reports;
    {
      std::lock_guard lock(mutex);
      reports.swap(ended);
      if (running && !final) reports.push_back({phase, done.load(), total});
    }
    for (const PhaseReport& r : reports) callback(r.phase, r.done, r.total);
  }
};

}  // namespace

void runInterruptibly(const std::function<void(const Progress&)>& work,
                      const py::object& callback) {
  using namespace std::chrono_literals;
  SharedProgress shared;
  const Progress progress = shared.callbacks();
  std::exception_ptr stage_failure;
  std::promise<void> finished;
  std::future<void> stopped = finished.get_future();
  std::thread worker([&] {
    try {
      work(progress);
    } catch (...) {
      stage_failure = std::current_exception();
    }
    finished.set_value();
  });

  // From here until the join nothing may leave this function early: the worker refers to it.
  std::exception_ptr python_failure;  // KeyboardInterrupt, or what the callback raised
  const bool reporting = !callback.is_none();
  for (;;) {
    bool done = false;
    {
      py::gil_scoped_release release;
      done = stopped.wait_for(100ms) == std::future_status::ready;
    }
    if (done) break;
    if (python_failure) continue;  // cancelling: wait for the stage to stop
    try {
      if (PyErr_CheckSignals() != 0) throw py::error_already_set();
      if (reporting) shared.report(callback, false);
    } catch (...) {
      python_failure = std::current_exception();
      shared.cancel.store(true);
    }
  }
  worker.join();

  if (python_failure) std::rethrow_exception(python_failure);
  if (stage_failure) std::rethrow_exception(stage_failure);
  if (reporting) shared.report(callback, true);
}

}  // namespace privmap::python
