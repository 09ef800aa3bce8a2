#pragma once
// The library's JSON documents (summaries, audits, run records) as plain Python objects:
// dicts, lists, str, int, float, bool and None, which pandas and json both take as they are.

#include <pybind11/pybind11.h>

#include <nlohmann/json.hpp>

namespace privmap::python {

pybind11::object toPython(const nlohmann::json& value);

}  // namespace privmap::python
