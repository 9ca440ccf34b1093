// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// Reading PLY from memory in the pass that checks it (`check_PLY_bytes.h`), into the polygon
// soup CGAL 5.5's `read_PLY(std::istream&, points, polygons)` gives for the same bytes. That
// reader read the bytes a second time, through an `istringstream` and a virtual call per value
// (doc/performance.md, "PLY in one pass"). What it takes, from its source:
// - points: `x`, `y`, `z` (the first property of each name; float or double, which the header
//   check demands) of every item of every element named `vertex` or `vertices`, appended;
// - polygons: for every element named `face` or `faces`, the list `vertex_indices`, else
//   `vertex_index`, when the first property of that name is a list of int or uint (int32,
//   uint32); an int index becomes a `std::size_t` by sign extension. Such an element without
//   that list fails the read, even when it has no items;
// - ASCII numbers as `operator>>` reads them: doubles with `strtod`, floats with `strtof`,
//   which fails, and so fails the read, on a value beyond float's range (`1e39`);
// - every other element and property (colours, normals, edges, halfedges, ...) is read and
//   ignored, and so are the bytes after the last element.
#ifndef MSSEG_IO_INTERNAL_PARSE_PLY_BYTES_H
#define MSSEG_IO_INTERNAL_PARSE_PLY_BYTES_H

#include <msseg/io/internal/check_PLY_bytes.h>
#include <msseg/io/internal/text_cursor.h>

#include <boost/endian/conversion.hpp>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

namespace msseg::io {
namespace internal {

/// the float `strtof` reads from `word`, which `check_PLY_ascii_value()` accepted as a number;
/// returns false where `operator>>` fails: the value rounds beyond float's range.
inline bool read_PLY_ascii_float(std::string_view word, float &value) {
  const std::from_chars_result r = std::from_chars(word.data(), word.data() + word.size(), value);
  if (r.ec == std::errc() && r.ptr == word.data() + word.size())
    return true;
  // a leading '+', an underflow to zero or a denormal, or an overflow: strtof says which
  value = std::strtof(std::string(word).c_str(), nullptr);
  return std::isfinite(value);
}

/// the value of type `T` stored at `at`, whose bytes are in the reverse of this machine's
/// order when `swap`.
template <class T> T load_PLY_binary(const char *at, bool swap) {
  unsigned char raw[sizeof(T)];
  std::memcpy(raw, at, sizeof(T));
  if (swap)
    std::reverse(raw, raw + sizeof(T));
  T value;
  std::memcpy(&value, raw, sizeof(T));
  return value;
}

/// the values of a PLY data walk that make the polygon soup, taken as CGAL's reader takes them.
template <class Point> class Ply_soup_values {
public:
  Ply_soup_values(const Ply_header &header, std::size_t data_bytes, std::vector<Point> &points,
                  std::vector<std::vector<std::size_t>> &polygons)
      : header_(header), data_bytes_(data_bytes), points_(points), polygons_(polygons),
        swap_(header.big_endian != (boost::endian::order::native == boost::endian::order::big)) {}

  /// false where CGAL's reader fails on what the check accepts.
  bool ok() const { return ok_; }

  void begin_element(std::size_t e) {
    const Ply_element &element = header_.elements[e];
    const std::size_t n = element.properties.size();
    roles_.assign(n, Role::ignored);
    is_float32_.assign(n, false);
    std::size_t item_bytes = 0; // the least an item takes (a binary list's length alone)
    for (std::size_t k = 0; k < n; ++k) {
      const Ply_property &p = element.properties[k];
      is_float32_[k] = p.type == "float" || p.type == "float32";
      item_bytes += header_.ascii ? 2 : ply_type_size(p.size_type.empty() ? p.type : p.size_type);
    }
    // reserve only what the data can hold, not what a lying header announces
    const bool fits = item_bytes > 0 && element.count <= data_bytes_ / item_bytes;
    vertices_ = element.name == "vertex" || element.name == "vertices";
    faces_ = element.name == "face" || element.name == "faces";
    if (vertices_) {
      for (std::size_t c = 0; c < 3; ++c) // the header check makes them float or double
        roles_[first_property(element, std::string(1, "xyz"[c]))] = coordinate_role(c);
      if (fits)
        points_.reserve(points_.size() + element.count);
    } else if (faces_) {
      std::size_t k = index_list(element, "vertex_indices");
      if (k == n)
        k = index_list(element, "vertex_index");
      if (k == n) {
        ok_ = false; // CGAL: "can't find vertex indices in PLY input"
        return;
      }
      const std::string &type = element.properties[k].type;
      roles_[k] = type == "int" || type == "int32" ? Role::int_indices : Role::uint_indices;
      if (fits)
        polygons_.reserve(polygons_.size() + element.count);
    }
  }

  void ascii_scalar(std::size_t k, std::string_view word, double value) {
    if (is_float32_[k]) {
      float f = 0;
      ok_ = read_PLY_ascii_float(word, f) && ok_;
      value = f;
    }
    if (is_coordinate(roles_[k]))
      xyz_[coordinate(roles_[k])] = value;
  }

  void ascii_list(std::size_t k, std::size_t length) {
    if (roles_[k] == Role::int_indices || roles_[k] == Role::uint_indices)
      polygons_.emplace_back().reserve(length);
  }

  void ascii_list_item(std::size_t k, std::string_view word, double value) {
    if (is_float32_[k]) {
      float f = 0;
      ok_ = read_PLY_ascii_float(word, f) && ok_;
    }
    if (roles_[k] == Role::int_indices) // the check bounds it to the type's range
      polygons_.back().push_back(
          static_cast<std::size_t>(static_cast<std::int32_t>(static_cast<long long>(value))));
    else if (roles_[k] == Role::uint_indices)
      polygons_.back().push_back(static_cast<std::size_t>(value));
  }

  void binary_scalar(std::size_t k, const char *at) {
    if (is_coordinate(roles_[k]))
      xyz_[coordinate(roles_[k])] = is_float32_[k]
                                        ? static_cast<double>(load_PLY_binary<float>(at, swap_))
                                        : load_PLY_binary<double>(at, swap_);
  }

  void binary_list(std::size_t k, const char *at, std::size_t length) {
    if (roles_[k] != Role::int_indices && roles_[k] != Role::uint_indices)
      return;
    std::vector<std::size_t> &polygon = polygons_.emplace_back(length);
    for (std::size_t j = 0; j < length; ++j, at += 4)
      polygon[j] = roles_[k] == Role::int_indices
                       ? static_cast<std::size_t>(load_PLY_binary<std::int32_t>(at, swap_))
                       : static_cast<std::size_t>(load_PLY_binary<std::uint32_t>(at, swap_));
  }

  void end_item() {
    if (vertices_)
      points_.emplace_back(xyz_[0], xyz_[1], xyz_[2]);
  }

private:
  enum class Role { ignored, x, y, z, int_indices, uint_indices };
  static Role coordinate_role(std::size_t c) { return static_cast<Role>(1 + c); }
  static bool is_coordinate(Role role) { return role >= Role::x && role <= Role::z; }
  static std::size_t coordinate(Role role) { return static_cast<std::size_t>(role) - 1; }

  /// the index of the first property named `name`, or the number of properties.
  static std::size_t first_property(const Ply_element &element, const std::string &name) {
    return static_cast<std::size_t>(
        std::find_if(element.properties.begin(), element.properties.end(),
                     [&](const Ply_property &p) { return p.name == name; }) -
        element.properties.begin());
  }

  /// the first property named `name` when it is a list of int or uint, as CGAL's reader
  /// takes vertex indices; else the number of properties.
  static std::size_t index_list(const Ply_element &element, const std::string &name) {
    const std::size_t k = first_property(element, name);
    if (k == element.properties.size() || element.properties[k].size_type.empty())
      return element.properties.size();
    const std::string &type = element.properties[k].type;
    const bool indices = type == "int" || type == "int32" || type == "uint" || type == "uint32";
    return indices ? k : element.properties.size();
  }

  const Ply_header &header_;
  std::size_t data_bytes_;
  std::vector<Point> &points_;
  std::vector<std::vector<std::size_t>> &polygons_;
  bool swap_;
  bool ok_ = true;
  bool vertices_ = false, faces_ = false;
  std::vector<Role> roles_;
  std::vector<bool> is_float32_;
  double xyz_[3] = {0, 0, 0};
};

/// reads the PLY file `bytes` (ASCII, binary little or big endian) into a polygon soup in one
/// pass that checks what `check_PLY_bytes()` checks, with its messages, and appends to
/// `points` and `polygons` what CGAL 5.5's `read_PLY()` appends for the same bytes. Returns
/// false where that reader fails on bytes the check accepts: a first line whose first word
/// is not `ply`, a face element without int or uint vertex indices, an ASCII float beyond
/// float's range. (Its reading of a `halfedge` element whose `source` or `target` is not a
/// uint casts to the wrong type, undefined behaviour; such elements are ignored here, as
/// every element it does not read.)
/// \throws msseg::io::Input_error naming the problem.
template <class Point>
bool parse_PLY_bytes(const std::string &bytes, std::vector<Point> &points,
                     std::vector<std::vector<std::size_t>> &polygons) {
  const Ply_header header = read_PLY_header(bytes);
  Ply_soup_values<Point> values(header, bytes.size() - header.data_begin, points, polygons);
  if (header.ascii)
    walk_PLY_ascii_data(bytes, header, values);
  else
    walk_PLY_binary_data(bytes, header, values);
  std::size_t i = 0; // the check takes "plyx" as the first line, CGAL its first word
  const bool signature =
      next_word_in(std::string_view(bytes).substr(0, bytes.find('\n')), i) == "ply";
  return signature && values.ok();
}

} // namespace internal
} // namespace msseg::io

#endif // MSSEG_IO_INTERNAL_PARSE_PLY_BYTES_H
