#pragma once
// NumPy arrays over the library's own buffers. A view is read-only and its `.base` is the
// Python object that owns the buffer, so no data is copied and the buffer lives as long as any
// array over it; a computed array (derived values) owns its data.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cstddef>
#include <span>
#include <vector>

namespace privmap::python {

/// A read-only 1-D view of `data`, kept alive by `owner`.
template <class T>
pybind11::array_t<T> view(std::span<const T> data, pybind11::handle owner) {
  pybind11::array_t<T> a({data.size()}, {sizeof(T)}, data.data(), owner);
  a.attr("setflags")(pybind11::arg("write") = false);
  return a;
}

/// A read-only rows × columns view of a row-major buffer.
template <class T>
pybind11::array_t<T> view(std::span<const T> data, std::size_t columns, pybind11::handle owner) {
  const std::size_t rows = columns ? data.size() / columns : 0;
  pybind11::array_t<T> a({rows, columns}, {columns * sizeof(T), sizeof(T)}, data.data(), owner);
  a.attr("setflags")(pybind11::arg("write") = false);
  return a;
}

/// An array that owns a copy of `values` (for derived values).
template <class T>
pybind11::array_t<T> owned(const std::vector<T>& values) {
  return pybind11::array_t<T>(values.size(), values.data());
}

}  // namespace privmap::python
