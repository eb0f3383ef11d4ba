// Helpers of the Python module: C++ vectors handed to numpy without a copy
// (the array owns the moved vector through a capsule).
#pragma once

#include <utility>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

namespace kicker::python {

namespace py = pybind11;

// an array over `v`'s memory, of the given shape; `v` is moved into the
// array's owner, so nothing is copied
template <class T>
py::array_t<T> adopt(std::vector<T>&& v, std::vector<py::ssize_t> shape) {
  auto* owned = new std::vector<T>(std::move(v));
  py::capsule owner(owned, [](void* p) { delete static_cast<std::vector<T>*>(p); });
  return py::array_t<T>(std::move(shape), owned->data(), owner);
}

template <class T>
py::array_t<T> adopt(std::vector<T>&& v) {
  auto n = static_cast<py::ssize_t>(v.size());
  return adopt(std::move(v), {n});
}

// a flat float64 array as a vector (converts other dtypes; the caller has
// checked the shape)
inline std::vector<double> to_vector(const py::array_t<double, py::array::c_style | py::array::forcecast>& a) {
  return std::vector<double>(a.data(), a.data() + a.size());
}

}  // namespace kicker::python
