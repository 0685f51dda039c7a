#pragma once
// Read-only looks into numpy arrays through numpy's object layout (pybind11's proxies), without
// the C-API calls, new references and dtype objects of py::array: airet.Agent checks every model
// array for changes on every call, and those checks were most of its per-step cost. Anything
// unusual (not C-contiguous, another dtype, a list) answers "not recognised" and callers fall
// back to the general path.
#include <cstddef>

#include <pybind11/numpy.h>

namespace airet::python::numpy_view {

using Proxy = pybind11::detail::PyArray_Proxy;

// The array behind `o`, or nullptr when `o` is not a numpy array.
inline const Proxy* array(PyObject* o) {
  if (o == nullptr || !pybind11::detail::npy_api::get().PyArray_Check_(o)) return nullptr;
  return pybind11::detail::array_proxy(o);
}

inline bool c_contiguous(const Proxy* a) {
  return (a->flags & pybind11::detail::npy_api::NPY_ARRAY_C_CONTIGUOUS_) != 0;
}

// A C-contiguous array of native float64.
inline bool is_float64(const Proxy* a) {
  const auto* d = pybind11::detail::array_descriptor_proxy(a->descr);
  return d->type_num == pybind11::detail::npy_api::NPY_DOUBLE_ && d->byteorder == '=' &&
         c_contiguous(a);
}

// A 1-D C-contiguous object array: its items are a PyObject* array (entries may be None).
inline bool is_object_vector(const Proxy* a) {
  const auto* d = pybind11::detail::array_descriptor_proxy(a->descr);
  return d->type_num == pybind11::detail::npy_api::NPY_OBJECT_ && a->nd == 1 && c_contiguous(a);
}

inline std::size_t size(const Proxy* a) {
  std::size_t n = 1;
  for (int d = 0; d < a->nd; ++d) n *= static_cast<std::size_t>(a->dimensions[d]);
  return n;
}

}  // namespace airet::python::numpy_view
