// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
#include "array_conversion.h"

#include <msseg/io/input_error.h>

#include <stdexcept>

namespace msseg_python {

namespace {

std::string shape_of(const py::array &a) {
  std::string text = "(";
  for (py::ssize_t d = 0; d < a.ndim(); ++d)
    text += (d ? ", " : "") + std::to_string(a.shape(d));
  return text + (a.ndim() == 1 ? ",)" : ")");
}

std::string dtype_name(const py::array &a) {
  return py::str(a.dtype()).cast<std::string>();
}

/// `object` as a NumPy array without copying one that already is.
py::array as_array(const py::handle &object, const std::string &name) {
  py::array a = py::array::ensure(object);
  if (!a)
    throw std::invalid_argument(name + " must be a NumPy array or convertible to one");
  return a;
}

void require_columns(const py::array &a, const std::string &name, const char *rows) {
  if (a.ndim() != 2 || a.shape(1) != 3)
    throw std::invalid_argument(name + " must have shape (" + rows + ", 3), got " + shape_of(a));
}

bool is_integer(const py::array &a) {
  return a.dtype().kind() == 'i' || a.dtype().kind() == 'u';
}

/// the rows of the signed integer array `faces`. A negative index wraps to a huge size_t,
/// which the repair reports as written ("-1").
std::vector<std::vector<std::size_t>> signed_polygons(const py::array &faces) {
  using Indices = py::array_t<long long, py::array::c_style | py::array::forcecast>;
  const Indices f = Indices::ensure(faces);
  std::vector<std::vector<std::size_t>> polygons;
  polygons.reserve(std::size_t(f.shape(0)));
  const long long *q = f.data();
  for (py::ssize_t i = 0; i < f.shape(0); ++i, q += 3)
    polygons.push_back({std::size_t(q[0]), std::size_t(q[1]), std::size_t(q[2])});
  return polygons;
}

/// the rows of the unsigned integer array `faces`, read as uint64 (a signed read would make
/// 2^63 + 5 negative); an index of `vertices` or more is refused here, as written, in the
/// repair's words (the repair would show such a size_t as a negative index).
std::vector<std::vector<std::size_t>> unsigned_polygons(const py::array &faces,
                                                        std::size_t vertices) {
  using Indices = py::array_t<unsigned long long, py::array::c_style | py::array::forcecast>;
  const Indices f = Indices::ensure(faces);
  std::vector<std::vector<std::size_t>> polygons;
  polygons.reserve(std::size_t(f.shape(0)));
  const unsigned long long *q = f.data();
  for (py::ssize_t i = 0; i < f.shape(0); ++i, q += 3) {
    for (int c = 0; c < 3 && vertices > 0; ++c)
      if (q[c] >= vertices)
        throw msseg::io::Input_error("face " + std::to_string(i) + " has vertex index " +
                                     std::to_string(q[c]) + ", out of range (" +
                                     std::to_string(vertices) +
                                     (vertices == 1 ? " vertex)" : " vertices)"));
    polygons.push_back({std::size_t(q[0]), std::size_t(q[1]), std::size_t(q[2])});
  }
  return polygons;
}

} // namespace

Soup soup_from_arrays(const py::handle &V, const py::handle &F) {
  const py::array vertices = as_array(V, "V");
  const py::array faces = as_array(F, "F");
  const char kind = vertices.dtype().kind();
  if (kind != 'f' && kind != 'i' && kind != 'u')
    throw std::invalid_argument("V must hold real numbers (e.g. float64), not " +
                                dtype_name(vertices));
  if (!is_integer(faces))
    throw std::invalid_argument("F must hold integer vertex indices (e.g. int32 or int64), not " +
                                dtype_name(faces));
  require_columns(vertices, "V", "n");
  require_columns(faces, "F", "m");
  // forcecast converts float32 and integers to float64 and copies strided arrays.
  using Doubles = py::array_t<double, py::array::c_style | py::array::forcecast>;
  const Doubles v = Doubles::ensure(vertices);
  Soup soup;
  soup.points.reserve(std::size_t(v.shape(0)));
  const double *p = v.data();
  for (py::ssize_t i = 0; i < v.shape(0); ++i, p += 3)
    soup.points.emplace_back(p[0], p[1], p[2]);
  if (faces.dtype().kind() == 'u')
    soup.polygons = unsigned_polygons(faces, soup.points.size());
  else
    soup.polygons = signed_polygons(faces);
  return soup;
}

std::vector<std::size_t> labels_from_array(const py::handle &labels, std::size_t faces,
                                           const std::string &name) {
  const py::array a = as_array(labels, name);
  if (!is_integer(a))
    throw std::invalid_argument(name + " must hold integer labels, not " + dtype_name(a));
  if (a.ndim() != 1 || std::size_t(a.shape(0)) != faces)
    throw std::invalid_argument(name + " must have shape (" + std::to_string(faces) +
                                ",), one label per face of F, got " + shape_of(a));
  std::vector<std::size_t> result(faces);
  if (a.dtype().kind() == 'u') { // read as uint64: a signed read would make 2^64 - 1 negative
    using Unsigned = py::array_t<unsigned long long, py::array::c_style | py::array::forcecast>;
    const Unsigned values = Unsigned::ensure(a);
    for (std::size_t k = 0; k < faces; ++k)
      result[k] = std::size_t(values.data()[k]);
    return result;
  }
  using Integers = py::array_t<long long, py::array::c_style | py::array::forcecast>;
  const Integers values = Integers::ensure(a);
  for (std::size_t k = 0; k < faces; ++k) {
    if (values.data()[k] < 0)
      throw std::invalid_argument(name + "[" + std::to_string(k) + "] is the negative label " +
                                  std::to_string(values.data()[k]));
    result[k] = std::size_t(values.data()[k]);
  }
  return result;
}

long long checked_integer(long long value, long long low, long long high, const std::string &name) {
  if (value < low)
    throw std::invalid_argument(name + " must be at least " + std::to_string(low) + ", got " +
                                std::to_string(value));
  if (value > high)
    throw std::invalid_argument(name + " must be at most " + std::to_string(high) + ", got " +
                                std::to_string(value));
  return value;
}

} // namespace msseg_python
