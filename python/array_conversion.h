// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// NumPy arrays to the library's inputs and back. Every check raises a one-line ValueError
// (through `std::invalid_argument`) naming the argument; what the library checks itself
// (indices out of range, NaN, an empty mesh) is left to it, so that the message is its own.
#ifndef MSSEG_PYTHON_ARRAY_CONVERSION_H
#define MSSEG_PYTHON_ARRAY_CONVERSION_H

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace msseg_python {

namespace py = pybind11;
using Kernel = CGAL::Simple_cartesian<double>; // the tool's kernel, so that results are its own
using Point = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;

/// the polygon soup of the arrays `V` (n x 3, any real or integer dtype, any strides) and
/// `F` (m x 3, any integer dtype), as the file readers hand it to the repair.
struct Soup {
  std::vector<Point> points;
  std::vector<std::vector<std::size_t>> polygons;
};

/// reads `V` and `F`; throws `std::invalid_argument` for a wrong shape or dtype.
Soup soup_from_arrays(const py::handle &V, const py::handle &F);

/// one non-negative integer label per face: `labels` is 1-D, of integer dtype and has
/// `faces` entries; `name` is the argument's name in messages.
std::vector<std::size_t> labels_from_array(const py::handle &labels, std::size_t faces,
                                           const std::string &name);

/// an `int` keyword argument that must lie in [low, high]: the tool's bounds and messages.
long long checked_integer(long long value, long long low, long long high, const std::string &name);

/// the dict `statistics`, if given, emptied and filled with the items of `d`: the keyword
/// `statistics` of the functions, as the named parameter `statistics(&s)` in C++.
inline void fill_statistics(const std::optional<py::dict> &statistics, const py::dict &d) {
  if (!statistics)
    return;
  statistics->attr("clear")(); // py::dict::clear() is not const; the dict is the caller's
  statistics->attr("update")(d);
}

/// `rows` x 3 float64, row i filled by `row(i, out)` with `out` pointing at its 3 values.
template <class RowWriter> py::array_t<double> rows_of_three(std::size_t rows, RowWriter row) {
  py::array_t<double> result({py::ssize_t(rows), py::ssize_t(3)});
  double *data = result.mutable_data();
  for (std::size_t i = 0; i < rows; ++i)
    row(i, data + 3 * i);
  return result;
}

/// a 1-D NumPy array of `T` with a copy of `values`.
template <class T, class U> py::array_t<T> vector_to_array(const std::vector<U> &values) {
  py::array_t<T> result(py::ssize_t(values.size()));
  T *data = result.mutable_data();
  for (std::size_t i = 0; i < values.size(); ++i)
    data[i] = static_cast<T>(values[i]);
  return result;
}

} // namespace msseg_python

#endif
