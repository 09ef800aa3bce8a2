#pragma once
// Long library calls from Python: the work runs on a thread of its own with the GIL released,
// while the calling thread waits in short slices, runs Python's signal handlers between them
// (PyErr_CheckSignals: Ctrl-C raises KeyboardInterrupt there, the only place it can) and calls
// the user's progress callback. A raised KeyboardInterrupt, or any exception from the
// callback, cancels the work through the library's own Progress::cancelled; the call then
// waits for the stage to stop (it throws Cancelled and leaves nothing half-written) and
// re-raises the Python exception. Other threads and the interpreter keep running meanwhile.

#include <pybind11/pybind11.h>

#include <exception>
#include <functional>
#include <optional>
#include <type_traits>
#include <utility>

#include "privmap/foundation/progress.hpp"

namespace privmap::python {

/// Runs `work(progress)` (no Python objects inside!) as above. `callback`: None, or a callable
/// taking (phase: str, done: int, total: int), called from the calling thread about ten times
/// a second while a phase runs and once when it ends.
void runInterruptibly(const std::function<void(const Progress&)>& work,
                      const pybind11::object& callback);

/// The same for work that returns a value.
template <class Work>
auto callInterruptibly(Work&& work, const pybind11::object& callback)
    -> std::invoke_result_t<Work, const Progress&> {
  std::optional<std::invoke_result_t<Work, const Progress&>> result;
  runInterruptibly([&](const Progress& progress) { result.emplace(work(progress)); }, callback);
  return std::move(*result);
}

}  // namespace privmap::python
