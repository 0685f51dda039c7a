// airet._core: the compiled half of the `airet` Python package (python/airet/__init__.py is the
// other half). docs/python.md describes the API.
#include <pybind11/pybind11.h>

#include "bindings.hpp"

PYBIND11_MODULE(_core, m) {
  m.doc() = "Airet: knowledge base, reasoner, active-inference engine and behaviour trees";
  airet::python::bind_errors(m);
  airet::python::bind_knowledge(m);
  airet::python::bind_reasoner(m);
  airet::python::bind_inference(m);
  airet::python::bind_bt(m);
}
