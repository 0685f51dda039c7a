#pragma once
// One function per bound room; module.cpp calls them in dependency order.
#include <pybind11/pybind11.h>

namespace airet::python {

void bind_errors(pybind11::module_& m);
void bind_knowledge(pybind11::module_& m);
void bind_reasoner(pybind11::module_& m);
void bind_inference(pybind11::module_& m);
void bind_bt(pybind11::module_& m);

}  // namespace airet::python
