#pragma once
// One function per bound room; module.cpp calls them in dependency order.
#include <exception>

#include <pybind11/pybind11.h>

namespace airet::python {

void bind_errors(pybind11::module_& m);
void bind_knowledge(pybind11::module_& m);
void bind_reasoner(pybind11::module_& m);
void bind_inference(pybind11::module_& m);
void bind_bt(pybind11::module_& m);

// The Python exception for a C++ one, as pybind11 raises it from a bound function (errors.cpp),
// for entry points that bypass pybind11's dispatcher (METH_FASTCALL functions): the rooms' errors
// as airet.Error subclasses, pybind11's and the standard exceptions as pybind11 translates them.
void set_python_error(const std::exception_ptr& p);
// Only the rooms' errors (airet::Error and its subclasses); false for any other exception.
bool set_airet_error(const std::exception_ptr& p);

}  // namespace airet::python
