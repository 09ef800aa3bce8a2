#include "errors.hpp"

#include <filesystem>
#include <string>

#include "privmap/foundation/input_error.hpp"
#include "privmap/foundation/progress.hpp"
#include "privmap/kernels/embree_device.hpp"

namespace py = pybind11;

namespace privmap::python {

void bindErrors(py::module_& m) {
  static py::exception<std::runtime_error> error(m, "Error", PyExc_RuntimeError);
  error.doc() = "A privmap failure that is not bad input (Embree); str() is the CLI's line.";
  static py::handle input_error = [&] {
    py::object bases = py::make_tuple(error, py::handle(PyExc_ValueError));
    py::object type = py::reinterpret_steal<py::object>(
        PyErr_NewExceptionWithDoc("privmap.InputError",
                                  "Bad input: str() is the one line the privmap command prints "
                                  "(the file and the field, what was expected and found).",
                                  bases.ptr(), nullptr));
    if (!type) throw py::error_already_set();
    m.attr("InputError") = type;
    return type.release();
  }();

  py::register_exception_translator([](std::exception_ptr failure) {
    try {
      if (failure) std::rethrow_exception(failure);
    } catch (const InputError& e) {
      PyErr_SetString(input_error.ptr(), e.what());
    } catch (const Cancelled&) {
      PyErr_SetString(PyExc_KeyboardInterrupt, "interrupted; the unfinished stage wrote nothing");
    } catch (const kernels::EmbreeError& e) {
      PyErr_SetString(error.ptr(), (std::string("embree: ") + e.what()).c_str());
    } catch (const std::filesystem::filesystem_error& e) {
      // As the command line words it: "<path>: Permission denied".
      const std::string line = e.path1().string() + ": " + e.code().message();
      PyErr_SetString(PyExc_OSError, line.c_str());
    }
  });
}

}  // namespace privmap::python
