#pragma once
// privmap's exceptions as Python's: the message is the one line `privmap` prints after
// "privmap: error: ".
//   privmap.InputError (a ValueError and a privmap.Error)  bad input: InputError
//   privmap.Error (a RuntimeError)                          Embree failures
//   OSError                                                 files that cannot be read or written
//   KeyboardInterrupt                                       a stage cancelled (Ctrl-C)

#include <pybind11/pybind11.h>

namespace privmap::python {

void bindErrors(pybind11::module_& m);

}  // namespace privmap::python
