#pragma once
// numpy <-> the engine's layout (include/airet/inference/model.hpp), in pymdp's conventions:
// A[m] (num_obs, s0, s1, ...) <-> a num_obs x prod(num_states) matrix over C-order joint states;
// B[f] (ns, ns, nc) <-> nc matrices B[f][u](s', s); C[m] (num_obs,) or (num_obs, T) <-> num_obs x
// T. A model array is a numpy object array (or a list) with one float array per modality or factor.
#include <string>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include "airet/inference/model.hpp"

namespace airet::python {

using inference::Matrix;
using inference::Vector;

// `h` as a C-contiguous float64 array (converted when it is not); ModelError "name: ..." when it
// cannot be.
pybind11::array_t<double> float_array(const pybind11::handle& h, const std::string& name);

// The sub-arrays of a model array (a list, tuple or object ndarray; a bare float ndarray counts
// as one sub-array, as pymdp's to_obj_array). `name` is for messages ("A").
std::vector<pybind11::array_t<double>> sub_arrays(const pybind11::handle& obj, const char* name);

Matrix A_from_numpy(const pybind11::array_t<double>& a, const std::string& name);
std::vector<Matrix> B_from_numpy(const pybind11::array_t<double>& b, const std::string& name);
Matrix C_from_numpy(const pybind11::array_t<double>& c, const std::string& name);
Vector vector_from_numpy(const pybind11::array_t<double>& v, const std::string& name);
// A column of an object array of vectors (qs): one Vector per entry.
std::vector<Vector> vectors_from_python(const pybind11::handle& obj, const char* name);
// A sequence of ints (an action, an observation); floats holding whole numbers are accepted
// (pymdp's actions are float arrays).
std::vector<int> ints_from_python(const pybind11::handle& obj, const char* name);

// A new uninitialised 1-D float64 array of n entries.
pybind11::array_t<double> new_float_vector(pybind11::ssize_t n);
pybind11::array_t<double> to_numpy(const Vector& v);
pybind11::array_t<double> A_to_numpy(const Matrix& A, int num_obs,
                                     const std::vector<int>& num_states);
pybind11::array_t<double> B_to_numpy(const std::vector<Matrix>& B);
// Result arrays made again in place once everyone else has dropped them. An airet.Agent step
// returns new qs, q_pi, G and action arrays, as pymdp does, and making and freeing numpy arrays was
// a large part of a step's binding cost. The pool keeps the last kSlots arrays it handed out; one
// is reused only while the pool holds the one reference to it (and to each of its items) and no
// weak reference, so no one can see it change. Otherwise a new array is made.
class ResultPool {
 public:
  // A 1-D float64 array holding data[0..n).
  pybind11::array_t<double> vector(const double* data, pybind11::ssize_t n);
  pybind11::array_t<double> vector(const Vector& v) { return vector(v.data(), v.size()); }
  // An object array of 1-D float64 arrays holding vs (pymdp's obj_array of beliefs).
  pybind11::array vectors(const std::vector<Vector>& vs);

 private:
  static constexpr std::size_t kSlots = 2;  // the published array and the one before it
  pybind11::object& slot_for_new();
  pybind11::object slots_[kSlots];
  std::size_t next_ = 0;
};

// An object array holding the given arrays (pymdp's obj_array).
pybind11::array object_array(const std::vector<pybind11::object>& items);
pybind11::array object_array_of(const std::vector<Vector>& vs);

}  // namespace airet::python
