#pragma once
// Read-only looks into numpy arrays through pybind11's public py::array / py::dtype interface
// (flags(), dtype().num(), ndim(), shape(), data()): no conversion, no new array, no copy.
// airet.Agent checks every model array for changes on every call, and a py::array_t<double>
// conversion there (forcecast, a new reference per array) was most of its per-step cost. Anything
// unusual (not C-contiguous, another dtype, a list) answers "not recognised" and callers fall
// back to the general path (py::array_t<double, c_style | forcecast>::ensure).
#include <cstddef>
#include <optional>

#include <pybind11/numpy.h>

namespace airet::python::numpy_view {

class View {
 public:
  // A view of `o` when it is a numpy array (test with operator bool); borrows a reference.
  explicit View(PyObject* o) {
    if (o != nullptr && pybind11::isinstance<pybind11::array>(o))
      array_.emplace(pybind11::reinterpret_borrow<pybind11::array>(o));
  }

  // (py::array's default constructor would make an empty numpy array: hence the optional.)
  explicit operator bool() const { return array_.has_value(); }

  bool c_contiguous() const { return (array_->flags() & pybind11::array::c_style) != 0; }

  // A C-contiguous array of native float64.
  bool is_float64() const {
    const pybind11::dtype d = array_->dtype();
    return d.num() == float64_num() && d.byteorder() == '=' && c_contiguous();
  }

  // A 1-D C-contiguous object array: its items are a PyObject* array (entries may be None).
  bool is_object_vector() const {
    return array_->dtype().kind() == 'O' && array_->ndim() == 1 && c_contiguous();
  }

  pybind11::ssize_t ndim() const { return array_->ndim(); }
  const pybind11::ssize_t* shape() const { return array_->shape(); }
  const void* data() const { return array_->data(); }

  std::size_t size() const { return static_cast<std::size_t>(array_->size()); }

 private:
  static int float64_num() {
    static const int num = pybind11::dtype::of<double>().num();
    return num;
  }

  std::optional<pybind11::array> array_;
};

}  // namespace airet::python::numpy_view
