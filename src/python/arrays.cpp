#include "arrays.hpp"

#include <cmath>
#include <limits>

namespace py = pybind11;

namespace airet::python {
namespace {

using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

[[noreturn]] void shape_error(const std::string& name, const std::string& what) {
  throw inference::ModelError(name + ": " + what);
}

}  // namespace

py::array_t<double> float_array(const py::handle& h, const std::string& name) {
  auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(h);
  if (!a) shape_error(name, "is not a numeric array");
  return a;
}

std::vector<py::array_t<double>> sub_arrays(const py::handle& obj, const char* name) {
  std::vector<py::array_t<double>> out;
  if (py::isinstance<py::array>(obj) &&
      py::reinterpret_borrow<py::array>(obj).dtype().kind() != 'O') {
    out.push_back(float_array(obj, name));
    return out;
  }
  if (!py::isinstance<py::sequence>(obj) && !py::isinstance<py::array>(obj))
    throw py::type_error(std::string(name) + " must be a numpy object array (or a list) of arrays");
  std::size_t i = 0;
  for (py::handle item : obj) {
    out.push_back(float_array(item, std::string(name) + "[" + std::to_string(i) + "]"));
    ++i;
  }
  return out;
}

Matrix A_from_numpy(const py::array_t<double>& a, const std::string& name) {
  if (a.ndim() < 2) shape_error(name, "needs at least 2 dimensions (outcomes, states...)");
  const auto rows = a.shape(0);
  const auto cols = a.size() / (rows ? rows : 1);
  return Eigen::Map<const RowMajor>(a.data(), rows, cols);
}

std::vector<Matrix> B_from_numpy(const py::array_t<double>& b, const std::string& name) {
  if (b.ndim() != 3)
    shape_error(name, "has " + std::to_string(b.ndim()) +
                          " dimensions, expected 3 (next state, state, control)");
  const auto n = b.shape(0), nc = b.shape(2);
  if (b.shape(1) != n) shape_error(name, "is not square in its first two dimensions");
  std::vector<Matrix> out(static_cast<std::size_t>(nc), Matrix(n, n));
  auto r = b.unchecked<3>();
  for (py::ssize_t u = 0; u < nc; ++u)
    for (py::ssize_t i = 0; i < n; ++i)
      for (py::ssize_t j = 0; j < n; ++j) out[static_cast<std::size_t>(u)](i, j) = r(i, j, u);
  return out;
}

Matrix C_from_numpy(const py::array_t<double>& c, const std::string& name) {
  if (c.ndim() == 1) return Eigen::Map<const Vector>(c.data(), c.shape(0));
  if (c.ndim() == 2) return Eigen::Map<const RowMajor>(c.data(), c.shape(0), c.shape(1));
  shape_error(name, "must have 1 or 2 dimensions (outcomes[, time])");
}

Vector vector_from_numpy(const py::array_t<double>& v, const std::string& name) {
  if (v.ndim() != 1) shape_error(name, "must be 1-dimensional");
  return Eigen::Map<const Vector>(v.data(), v.shape(0));
}

std::vector<Vector> vectors_from_python(const py::handle& obj, const char* name) {
  std::vector<Vector> out;
  std::size_t i = 0;
  for (auto& a : sub_arrays(obj, name))
    out.push_back(vector_from_numpy(a, std::string(name) + "[" + std::to_string(i++) + "]"));
  return out;
}

std::vector<int> ints_from_python(const py::handle& obj, const char* name) {
  std::vector<int> out;
  auto one = [&](const py::handle& x, std::size_t i) {
    if (py::isinstance<py::array>(x) && py::reinterpret_borrow<py::array>(x).ndim() > 0)
      throw py::type_error(std::string(name) + "[" + std::to_string(i) +
                           "]: one-hot or distributional entries are not supported "
                           "(give the index)");
    const double d = py::cast<double>(x);
    if (d != std::floor(d))
      throw py::value_error(std::string(name) + "[" + std::to_string(i) +
                            "]: " + std::to_string(d) + " is not an index");
    out.push_back(static_cast<int>(d));
  };
  if (PyNumber_Check(obj.ptr()) && !py::isinstance<py::array>(obj)) {
    one(obj, 0);
    return out;
  }
  // The usual case, a list or tuple of Python ints, without the general conversions.
  if (PyList_CheckExact(obj.ptr()) || PyTuple_CheckExact(obj.ptr())) {
    PyObject* const* items = PySequence_Fast_ITEMS(obj.ptr());
    const auto n = static_cast<std::size_t>(PySequence_Fast_GET_SIZE(obj.ptr()));
    out.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
      if (PyLong_CheckExact(items[i])) {
        int overflow = 0;
        const long v = PyLong_AsLongAndOverflow(items[i], &overflow);
        if (!overflow && v >= std::numeric_limits<int>::min() &&
            v <= std::numeric_limits<int>::max()) {
          out.push_back(static_cast<int>(v));
          continue;
        }
      }
      one(items[i], i);
    }
    return out;
  }
  std::size_t i = 0;
  for (py::handle x : obj) one(x, i++);
  return out;
}

namespace {
// A new 1-D numpy array of `n` entries of numpy type `type_num` (NumPy's own constructor, without
// the shape and stride vectors py::array builds: results are made on every call of airet.Agent).
PyObject* new_vector(py::ssize_t n, int type_num) {
  auto& api = py::detail::npy_api::get();
  const Py_intptr_t dims[1] = {n};
  PyObject* descr = api.PyArray_DescrFromType_(type_num);  // a new reference, stolen below
  if (!descr) throw py::error_already_set();
  PyObject* out =
      api.PyArray_NewFromDescr_(api.PyArray_Type_, descr, 1, dims, nullptr, nullptr, 0, nullptr);
  if (!out) throw py::error_already_set();
  return out;
}
}  // namespace

py::array_t<double> new_float_vector(py::ssize_t n) {
  return py::reinterpret_steal<py::array_t<double>>(
      new_vector(n, py::detail::npy_api::NPY_DOUBLE_));
}

py::array_t<double> to_numpy(const Vector& v) {
  auto out = new_float_vector(v.size());
  std::copy(v.data(), v.data() + v.size(), out.mutable_data());
  return out;
}

py::array_t<double> A_to_numpy(const Matrix& A, int num_obs, const std::vector<int>& num_states) {
  std::vector<py::ssize_t> shape{num_obs};
  shape.insert(shape.end(), num_states.begin(), num_states.end());
  py::array_t<double> out(shape);
  Eigen::Map<RowMajor>(out.mutable_data(), A.rows(), A.cols()) = A;
  return out;
}

py::array_t<double> B_to_numpy(const std::vector<Matrix>& B) {
  const auto n = B.front().rows();
  const auto nc = static_cast<py::ssize_t>(B.size());
  py::array_t<double> out({n, n, nc});
  auto w = out.mutable_unchecked<3>();
  for (py::ssize_t u = 0; u < nc; ++u)
    for (py::ssize_t i = 0; i < n; ++i)
      for (py::ssize_t j = 0; j < n; ++j) w(i, j, u) = B[static_cast<std::size_t>(u)](i, j);
  return out;
}

py::array object_array(const std::vector<py::object>& items) {
  auto out = py::reinterpret_steal<py::array>(
      new_vector(static_cast<py::ssize_t>(items.size()), py::detail::npy_api::NPY_OBJECT_));
  for (std::size_t i = 0; i < items.size(); ++i) {
    // A new object array's slots are NULL (or None): release what is there, store a new reference.
    PyObject** slot = static_cast<PyObject**>(out.mutable_data()) + i;
    PyObject* old = *slot;
    *slot = items[i].inc_ref().ptr();
    Py_XDECREF(old);
  }
  return out;
}

namespace {
// Only the caller's reference (the pool's, or the holding object array's) and no weak reference.
bool sole_reference(PyObject* o) {
  if (Py_REFCNT(o) != 1) return false;
  const Py_ssize_t offset = Py_TYPE(o)->tp_weaklistoffset;
  return offset <= 0 ||
         *reinterpret_cast<PyObject**>(reinterpret_cast<char*>(o) + offset) == nullptr;
}

// A writeable 1-D float64 array of n entries that owns its data; its buffer, or nullptr.
double* float_vector_buffer(PyObject* o, py::ssize_t n) {
  static const int float64 = py::dtype::of<double>().num();
  if (!py::isinstance<py::array>(o)) return nullptr;
  auto a = py::reinterpret_borrow<py::array>(o);
  if (a.ndim() != 1 || a.shape(0) != n || !(a.flags() & py::array::c_style) || !a.writeable() ||
      !a.owndata())
    return nullptr;
  const py::dtype d = a.dtype();
  if (d.num() != float64 || d.byteorder() != '=') return nullptr;
  return static_cast<double*>(a.mutable_data());
}
}  // namespace

py::object& ResultPool::slot_for_new() {
  py::object& slot = slots_[next_];
  next_ = (next_ + 1) % kSlots;
  return slot;
}

py::array_t<double> ResultPool::vector(const double* data, py::ssize_t n) {
  for (py::object& slot : slots_)
    if (slot && sole_reference(slot.ptr()))
      if (double* buffer = float_vector_buffer(slot.ptr(), n)) {
        std::copy(data, data + n, buffer);
        return py::reinterpret_borrow<py::array_t<double>>(slot);
      }
  auto out = new_float_vector(n);
  std::copy(data, data + n, out.mutable_data());
  slot_for_new() = out;
  return out;
}

py::array ResultPool::vectors(const std::vector<Vector>& vs) {
  const auto n = vs.size();
  for (py::object& slot : slots_) {
    if (!slot || !sole_reference(slot.ptr())) continue;
    if (!py::isinstance<py::array>(slot)) continue;
    const auto a = py::reinterpret_borrow<py::array>(slot);
    if (a.dtype().kind() != 'O' || a.ndim() != 1 || a.shape(0) != static_cast<py::ssize_t>(n) ||
        !(a.flags() & py::array::c_style))
      continue;
    PyObject* const* items = static_cast<PyObject* const*>(a.data());
    std::vector<double*> buffers(n);
    bool fits = true;
    for (std::size_t i = 0; i < n && fits; ++i)
      fits = items[i] != nullptr && sole_reference(items[i]) &&
             (buffers[i] = float_vector_buffer(items[i], vs[i].size())) != nullptr;
    if (!fits) continue;
    for (std::size_t i = 0; i < n; ++i)
      std::copy(vs[i].data(), vs[i].data() + vs[i].size(), buffers[i]);
    return py::reinterpret_borrow<py::array>(slot);
  }
  py::array out = object_array_of(vs);
  slot_for_new() = out;
  return out;
}

py::array object_array_of(const std::vector<Vector>& vs) {
  std::vector<py::object> items;
  items.reserve(vs.size());
  for (const Vector& v : vs) items.push_back(to_numpy(v));
  return object_array(items);
}

}  // namespace airet::python
