// Every C++ exception the rooms throw becomes a Python exception here, and only here.
//
//   airet.Error                      airet::Error, the root of every room's errors
//   ├── airet.KnowledgeError         knowledge::KnowledgeError ("FILE:LINE: what")
//   │   └── airet.UnknownNameError   knowledge::UnknownNameError (also LookupError; .suggestions)
//   ├── airet.QueryError             reasoner::QueryError (also LookupError; .name, .suggestions)
//   ├── airet.ModelError             inference::ModelError (also ValueError: "A[0][:][1]: ...")
//   └── airet.TreeError              bt::RuntimeError / bt::LogicError (also RuntimeError)
//
#include <exception>
#include <new>
#include <stdexcept>

#include "airet/bt/types.hpp"
#include "airet/error.hpp"
#include "airet/inference/model.hpp"
#include "airet/knowledge/diagnostic.hpp"
#include "airet/reasoner/reasoner.hpp"
#include "bindings.hpp"

namespace py = pybind11;

namespace airet::python {
namespace {

// Created once at import and kept for the life of the interpreter (pybind11's recommended way:
// the handles are never released, so no destructor runs after the interpreter is gone).
PyObject* g_error = nullptr;
PyObject* g_knowledge = nullptr;
PyObject* g_unknown_name = nullptr;
PyObject* g_query = nullptr;
PyObject* g_model = nullptr;
PyObject* g_tree = nullptr;

PyObject* make(py::module_& m, const char* name, py::tuple bases, const char* doc) {
  const std::string qualified = std::string("airet.") + name;
  PyObject* type = PyErr_NewExceptionWithDoc(qualified.c_str(), doc, bases.ptr(), nullptr);
  if (!type) throw py::error_already_set();
  m.add_object(name, py::handle(type));  // the module holds one reference, we keep another
  Py_INCREF(type);
  return type;
}

void raise_with_names(PyObject* type, const char* what, const std::string& name,
                      const std::vector<std::string>& suggestions) {
  py::object error = py::reinterpret_steal<py::object>(PyObject_CallFunction(type, "s", what));
  if (!error) return;  // PyErr already set
  py::list names;
  for (const std::string& s : suggestions) names.append(s);
  if (PyObject_SetAttrString(error.ptr(), "name", py::str(name).ptr()) != 0 ||
      PyObject_SetAttrString(error.ptr(), "suggestions", names.ptr()) != 0)
    return;  // PyErr already set
  PyErr_SetObject(type, error.ptr());
}

}  // namespace

void bind_errors(py::module_& m) {
  g_error = make(m, "Error", py::make_tuple(py::handle(PyExc_Exception)),
                 "Root of every error raised by airet.");
  g_knowledge = make(m, "KnowledgeError", py::make_tuple(py::handle(g_error)),
                     "Malformed knowledge or an invalid update; the message is FILE:LINE: what.");
  g_unknown_name = make(
      m, "UnknownNameError", py::make_tuple(py::handle(g_knowledge), py::handle(PyExc_LookupError)),
      "A name that matches no term (or several); .name and .suggestions (closest names).");
  g_query =
      make(m, "QueryError", py::make_tuple(py::handle(g_error), py::handle(PyExc_LookupError)),
           "A reasoner query naming an unknown robot, object, target or component.");
  g_model = make(m, "ModelError", py::make_tuple(py::handle(g_error), py::handle(PyExc_ValueError)),
                 "An invalid generative model; the message names the array and the index.");
  g_tree = make(m, "TreeError", py::make_tuple(py::handle(g_error), py::handle(PyExc_RuntimeError)),
                "An invalid behaviour tree (FILE:LINE: what) or a runtime misuse of one.");

  // Exceptions that are not the rooms' go on to pybind11's translators (rethrown).
  py::register_exception_translator([](std::exception_ptr p) {
    if (!set_airet_error(p)) std::rethrow_exception(p);
  });
}

bool set_airet_error(const std::exception_ptr& p) {
  try {
    if (p) std::rethrow_exception(p);
  } catch (const knowledge::UnknownNameError& e) {
    raise_with_names(g_unknown_name, e.what(), e.name(), e.suggestions());
  } catch (const knowledge::KnowledgeError& e) {
    PyErr_SetString(g_knowledge, e.what());
  } catch (const reasoner::QueryError& e) {
    raise_with_names(g_query, e.what(), e.name(), e.suggestions());
  } catch (const inference::ModelError& e) {
    PyErr_SetString(g_model, e.what());
  } catch (const bt::RuntimeError& e) {
    PyErr_SetString(g_tree, e.what());
  } catch (const bt::LogicError& e) {
    PyErr_SetString(g_tree, e.what());
  } catch (const airet::Error& e) {  // every other room's error
    PyErr_SetString(g_error, e.what());
  } catch (...) {
    return false;
  }
  return true;
}

void set_python_error(const std::exception_ptr& p) {
  if (set_airet_error(p)) return;
  // pybind11's own exceptions, then its default translation of the standard ones.
  try {
    std::rethrow_exception(p);
  } catch (py::error_already_set& e) {
    e.restore();
  } catch (const py::builtin_exception& e) {
    e.set_error();
  } catch (const std::bad_alloc& e) {
    PyErr_SetString(PyExc_MemoryError, e.what());
  } catch (const std::out_of_range& e) {
    PyErr_SetString(PyExc_IndexError, e.what());
  } catch (const std::overflow_error& e) {
    PyErr_SetString(PyExc_OverflowError, e.what());
  } catch (const std::domain_error& e) {
    PyErr_SetString(PyExc_ValueError, e.what());
  } catch (const std::invalid_argument& e) {
    PyErr_SetString(PyExc_ValueError, e.what());
  } catch (const std::length_error& e) {
    PyErr_SetString(PyExc_ValueError, e.what());
  } catch (const std::range_error& e) {
    PyErr_SetString(PyExc_ValueError, e.what());
  } catch (const std::exception& e) {
    PyErr_SetString(PyExc_RuntimeError, e.what());
  } catch (...) {
    PyErr_SetString(PyExc_RuntimeError, "unknown C++ exception");
  }
}

}  // namespace airet::python
