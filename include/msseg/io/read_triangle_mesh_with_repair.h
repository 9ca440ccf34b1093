// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// Loading real, messy meshes: pick the reader from the format, read a polygon soup from the
// bytes in memory (OFF, plain OBJ and PLY with msseg's checking parsers, STL and other OBJ by
// CGAL) and hand it to `polygon_soup_to_triangle_mesh_with_repair()`.
// doc/robustness.md lists every repair, every error and every documented result.
#ifndef MSSEG_IO_READ_TRIANGLE_MESH_WITH_REPAIR_H
#define MSSEG_IO_READ_TRIANGLE_MESH_WITH_REPAIR_H

#include <msseg/io/Mesh_repair_report.h>
#include <msseg/io/input_error.h>
#include <msseg/io/internal/check_PLY_bytes.h>
#include <msseg/io/internal/explain_reader_failure.h>
#include <msseg/io/internal/parse_OBJ_text.h>
#include <msseg/io/internal/parse_OFF_text.h>
#include <msseg/io/internal/parse_PLY_bytes.h>
#include <msseg/io/polygon_soup_to_triangle_mesh_with_repair.h>

#include <CGAL/IO/OBJ.h>
#include <CGAL/IO/OFF.h>
#include <CGAL/IO/PLY.h>
#include <CGAL/IO/STL.h>
#include <CGAL/Kernel_traits.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstddef>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <new>
#include <sstream>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace msseg::io {
namespace internal {

inline std::string lower_extension(std::string format) {
  if (!format.empty() && format[0] == '.')
    format.erase(0, 1);
  for (char &c : format)
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return format;
}

/// all the bytes of `in`, read in blocks into a string reserved to the size when the stream
/// can tell it: a character at a time, and growing the string, cost several times as long
/// (doc/performance.md, "Reading").
inline std::string read_all_bytes(std::istream &in) {
  std::string bytes;
  const std::istream::pos_type start = in.tellg();
  if (start != std::istream::pos_type(-1) && in.seekg(0, std::ios::end)) {
    const std::istream::pos_type end = in.tellg();
    if (end != std::istream::pos_type(-1) && end > start)
      bytes.reserve(static_cast<std::size_t>(end - start));
    in.seekg(start);
  }
  in.clear();
  std::vector<char> block(1 << 16);
  while (in.read(block.data(), static_cast<std::streamsize>(block.size())) || in.gcount() > 0)
    bytes.append(block.data(), static_cast<std::size_t>(in.gcount()));
  return bytes;
}

/// whether any polygon of `polygons` has an index of `points` or more.
inline bool has_index_out_of_range(const std::vector<std::vector<std::size_t>> &polygons,
                                   std::size_t points) {
  for (const std::vector<std::size_t> &polygon : polygons)
    for (std::size_t index : polygon)
      if (index >= points)
        return true;
  return false;
}

/// prepares the `bytes` of a file in the format `type` for reading, or refuses them with a
/// message that says what they are: a gzip stream is refused, a UTF-8 byte order mark before
/// a text header is dropped, and an OFF or OBJ file whose lines end in CR alone (classic Mac
/// OS) gets LF line ends; a PLY file with such lines is refused (its binary data may hold
/// CR bytes, which no conversion may touch).
inline void prepare_bytes(std::string &bytes, const std::string &type, const std::string &upper) {
  if (bytes.size() >= 2 && bytes[0] == '\x1f' && bytes[1] == '\x8b')
    fail_file(upper, "the file is gzip-compressed; decompress it first (gunzip)");
  const bool bom = bytes.size() >= 3 && bytes.compare(0, 3, "\xef\xbb\xbf") == 0;
  if (bom && (type != "stl" || bytes.compare(3, 5, "solid") == 0)) // not a binary STL header
    bytes.erase(0, 3);
  if (bytes.find('\r') == std::string::npos || bytes.find('\n') != std::string::npos)
    return;
  if (type == "ply")
    fail_file(upper, "its lines end in CR alone (classic Mac OS line ends); PLY needs LF or CRLF");
  if (type == "off" || type == "obj")
    std::replace(bytes.begin(), bytes.end(), '\r', '\n');
}

/// reads the polygon soup of `bytes`, in the format `type` ("off", "obj", "ply" or "stl"):
/// OFF and PLY with msseg's checking parsers, plain OBJ with msseg's parser, the rest with the
/// per-format readers `CGAL::IO::read_polygon_soup()` dispatches to. PLY goes to CGAL's
/// reader, on checked bytes, only for a point type whose kernel reads coordinates as floats.
/// `upper` is the format's name in the messages.
template <class Point>
void read_checked_polygon_soup(const std::string &bytes, const std::string &type,
                               const std::string &upper, std::vector<Point> &points,
                               std::vector<std::vector<std::size_t>> &polygons) {
  bool ok = false;
  try {
    if (type == "off") {
      ok = parse_OFF_text(bytes, points, polygons);
    } else if (type == "ply") {
      // CGAL reads coordinates as doubles, as msseg's parser does, unless the kernel's are floats
      typedef typename CGAL::Kernel_traits<Point>::Kernel::FT FT;
      if constexpr (std::is_same_v<typename CGAL::IO::Convert_FT<FT>::type, double>) {
        ok = parse_PLY_bytes(bytes, points, polygons);
      } else {
        check_PLY_bytes(bytes);
        std::istringstream data(bytes, std::ios::in | std::ios::binary);
        ok = CGAL::IO::read_PLY(data, points, polygons, CGAL::parameters::verbose(false));
      }
    } else if (type == "obj") {
      ok = parse_plain_OBJ_text(bytes, points, polygons);
      if (!ok) { // not plain: CGAL's reader, quirks and all
        points.clear();
        polygons.clear();
        std::istringstream text(bytes);
        ok = CGAL::IO::read_OBJ(text, points, polygons, CGAL::parameters::verbose(false));
        // it reads index 0 as the vertex after the last: name the index as written
        if (ok && has_index_out_of_range(polygons, points.size()))
          throw_if_OBJ_index_out_of_range(bytes);
      }
    } else {
      std::istringstream data(bytes, std::ios::in | std::ios::binary);
      ok = CGAL::IO::read_STL(data, points, polygons, CGAL::parameters::verbose(false));
    }
  } catch (const Input_error &) {
    throw;
  } catch (const std::exception &e) { // std::length_error or std::bad_alloc from a count
    throw Input_error("not a valid " + upper + " file (" + e.what() + ")");
  }
  if (ok)
    return;
  if (type != "stl" || bytes.compare(0, 5, "solid") == 0) // text, not binary STL
    throw_if_non_finite_word(bytes, upper);
  if (type == "obj")
    throw_if_OBJ_index_out_of_range(bytes);
  if (polygons.empty() && !points.empty() && type == "obj")
    throw Input_error("no faces");
  throw Input_error("not a valid " + upper + " file (CGAL's reader failed)");
}

} // namespace internal

/// reads a mesh in the format `format` ("off", "obj", "ply" or "stl", case-insensitive, an
/// optional leading dot) from `in`, repairs it and builds the triangle mesh `mesh`; see the
/// path overload. Messages do not name a file.
///
/// \tparam PolygonMesh as for the path overload.
/// \tparam NamedParameters a sequence of \ref bgl_namedparameters "Named Parameters".
///
/// \param in the bytes of the file, read to the end.
/// \param format the file format.
/// \param mesh the output mesh.
/// \param np an optional sequence of named parameters among the ones listed below.
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{a property map associating points to the vertices of `mesh`,
///                           held outside `mesh` (clearing a `Surface_mesh` removes its
///                           property maps)}
///     \cgalParamType{a model of `WritablePropertyMap` with
///                    `boost::graph_traits<PolygonMesh>::%vertex_descriptor` as key type}
///     \cgalParamDefault{`boost::get(CGAL::vertex_point, mesh)`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// \throws msseg::io::Input_error as the path overload, without the path.
template <class PolygonMesh, class NamedParameters = CGAL::parameters::Default_named_parameters>
Mesh_repair_report
read_triangle_mesh_with_repair(std::istream &in, const std::string &format, PolygonMesh &mesh,
                               const NamedParameters &np = CGAL::parameters::default_values()) {
  typedef typename CGAL::GetVertexPointMap<PolygonMesh, NamedParameters>::type Vertex_point_map;
  typedef typename boost::property_traits<Vertex_point_map>::value_type Point;
  const std::string type = internal::lower_extension(format);
  if (type != "off" && type != "obj" && type != "ply" && type != "stl")
    throw Input_error("unsupported format '" + format.substr(0, 30) +
                      "' (expected off, obj, ply or stl)");
  std::string bytes;
  try {
    bytes = internal::read_all_bytes(in);
  } catch (const std::bad_alloc &) {
    throw Input_error("the file does not fit in memory");
  }
  if (bytes.empty())
    throw Input_error("empty file");
  std::string upper = type;
  for (char &c : upper)
    c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  internal::prepare_bytes(bytes, type, upper);

  std::vector<Point> points;
  std::vector<std::vector<std::size_t>> polygons;
  internal::read_checked_polygon_soup(bytes, type, upper, points, polygons);
  return polygon_soup_to_triangle_mesh_with_repair(std::move(points), std::move(polygons), mesh,
                                                   np);
}

/// reads the mesh file `path` (OFF, OBJ, PLY or STL, from its extension), repairs it and
/// builds the triangle mesh `mesh` (see `polygon_soup_to_triangle_mesh_with_repair()` for the
/// repairs). Returns what loading changed; `report.input_face_to_face[k]` is the index, in
/// `faces(mesh)` order, of the mesh face that carries the label of the k-th face of the file.
///
/// OFF is parsed and checked in one pass (counts against the file size, every line), plain
/// OBJ is parsed as CGAL's reader would read it, and PLY is parsed and checked (counts, every
/// list length) in one pass into what CGAL's reader would read; colours, normals and texture
/// coordinates are ignored; binary, homogeneous and n-dimensional OFF are refused.
///
/// \tparam PolygonMesh a model of `MutableFaceGraph` whose faces iterate in insertion order
///         from empty (`CGAL::Surface_mesh`, `CGAL::Polyhedron_3`); it is cleared first.
/// \tparam NamedParameters a sequence of \ref bgl_namedparameters "Named Parameters".
///
/// \param path the file to read.
/// \param mesh the output mesh.
/// \param np an optional sequence of named parameters among the ones listed below.
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{a property map associating points to the vertices of `mesh`,
///                           held outside `mesh` (clearing a `Surface_mesh` removes its
///                           property maps);
///                           its value type is the point type the file is read into}
///     \cgalParamType{a model of `WritablePropertyMap` with
///                    `boost::graph_traits<PolygonMesh>::%vertex_descriptor` as key type}
///     \cgalParamDefault{`boost::get(CGAL::vertex_point, mesh)`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// \throws msseg::io::Input_error with a one-line message starting with the path, for a missing
///         or unreadable file, a directory, an empty file, an unknown extension, malformed or
///         truncated content, NaN, infinite or too large coordinates, indices out of range,
///         no faces, or only degenerate faces.
template <class PolygonMesh, class NamedParameters = CGAL::parameters::Default_named_parameters>
Mesh_repair_report
read_triangle_mesh_with_repair(const std::string &path, PolygonMesh &mesh,
                               const NamedParameters &np = CGAL::parameters::default_values()) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec); // through symlinks
  if (!fs::exists(status))
    throw Input_error("cannot read '" + path + "': no such file");
  if (fs::is_directory(status))
    throw Input_error("cannot read '" + path + "': it is a directory");
  // A device, a pipe or a socket may never end (a link to /dev/zero read until memory ran out).
  if (!fs::is_regular_file(status))
    throw Input_error("cannot read '" + path + "': not a regular file (" +
                      (fs::is_character_file(status) ? "a character device"
                       : fs::is_block_file(status)   ? "a block device"
                       : fs::is_fifo(status)         ? "a pipe"
                                                     : "a socket") +
                      "); mesh files are read whole, so only regular files are");
  std::ifstream in(path, std::ios::in | std::ios::binary);
  if (!in)
    throw Input_error("cannot read '" + path + "': " + std::strerror(errno));
  const std::string extension = fs::path(path).extension().string();
  if (extension.empty())
    throw Input_error("cannot read '" + path +
                      "': no extension (expected .off, .obj, .ply or .stl)");
  try {
    return read_triangle_mesh_with_repair(in, extension, mesh, np);
  } catch (const Input_error &e) {
    throw Input_error("'" + path + "': " + e.what());
  }
}

} // namespace msseg::io

#endif // MSSEG_IO_READ_TRIANGLE_MESH_WITH_REPAIR_H
