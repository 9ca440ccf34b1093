// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
#include "mesh_writers.h"

#include "output_files.h"
#include "tool_options.h"

#include <CGAL/boost/graph/IO/STL.h>

#include <algorithm>
#include <charconv>
#include <cstdint>
#include <cstring>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace msseg_tool {

namespace {

bool host_is_little_endian() {
  const std::uint16_t one = 1;
  unsigned char first = 0;
  std::memcpy(&first, &one, 1);
  return first == 1;
}

/// appends the bytes of `value`, least significant first, whatever the host's byte order.
template <class T> void append_little_endian(std::string &out, T value) {
  char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  if (!host_is_little_endian())
    std::reverse(bytes, bytes + sizeof(T));
  out.append(bytes, sizeof(T));
}

/// appends the shortest text that reads back as `value` (an integer or a double).
template <class T> void append_text(std::string &out, T value) {
  char text[32];
  const std::to_chars_result r = std::to_chars(text, text + sizeof text, value);
  out.append(text, r.ptr);
}

/// the number of each vertex in the file: its rank in `vertices(mesh)`, as CGAL's writers do.
std::vector<int> vertex_numbers(const Mesh &mesh) {
  if (mesh.number_of_vertices() > std::size_t(std::numeric_limits<int>::max()))
    throw std::runtime_error("too many vertices for int vertex indices");
  std::vector<int> number(mesh.num_vertices(), -1);
  int next = 0;
  for (auto v : vertices(mesh))
    number[std::size_t(v)] = next++;
  return number;
}

/// the vertex numbers of the corners of `f`, in the order of the face.
std::vector<int> corners(const Mesh &mesh, Mesh::Face_index f, const std::vector<int> &number) {
  std::vector<int> result;
  for (auto v : vertices_around_face(halfedge(f, mesh), mesh))
    result.push_back(number[std::size_t(v)]);
  return result;
}

std::string ply_header(const Mesh &mesh, bool ascii, const Face_attributes &attributes) {
  std::string h = "ply\nformat ";
  h += ascii ? "ascii" : "binary_little_endian";
  h += " 1.0\nelement vertex " + std::to_string(mesh.number_of_vertices()) +
       "\nproperty double x\nproperty double y\nproperty double z\nelement face " +
       std::to_string(mesh.number_of_faces()) + "\nproperty list uchar int vertex_indices\n";
  if (attributes.colors)
    h += "property uchar red\nproperty uchar green\nproperty uchar blue\nproperty uchar alpha\n";
  if (attributes.charts)
    h += "property int chart\n";
  return h + "end_header\n";
}

void append_face_attributes(std::string &out, Mesh::Face_index f, bool ascii,
                            const Face_attributes &attributes) {
  if (attributes.colors) {
    const CGAL::IO::Color &c = (*attributes.colors)[std::size_t(f)];
    for (unsigned char channel : {c.red(), c.green(), c.blue(), c.alpha()}) {
      if (ascii) {
        out += ' ';
        append_text(out, int(channel));
      } else {
        out += char(channel);
      }
    }
  }
  if (attributes.charts) {
    const int chart = int((*attributes.charts)[std::size_t(f)]);
    if (ascii) {
      out += ' ';
      append_text(out, chart);
    } else {
      append_little_endian(out, std::int32_t(chart));
    }
  }
}

std::string ply_bytes(const Mesh &mesh, bool ascii, const Face_attributes &attributes) {
  std::string out = ply_header(mesh, ascii, attributes);
  for (auto v : vertices(mesh)) {
    const Point &p = mesh.point(v);
    for (int i = 0; i < 3; ++i) {
      if (ascii) {
        append_text(out, p[i]);
        out += i < 2 ? ' ' : '\n';
      } else {
        append_little_endian(out, double(p[i]));
      }
    }
  }
  const std::vector<int> number = vertex_numbers(mesh);
  for (auto f : faces(mesh)) {
    const std::vector<int> c = corners(mesh, f, number);
    if (c.size() > 255)
      throw std::runtime_error("a face of more than 255 vertices does not fit PLY's uchar count");
    if (ascii)
      append_text(out, int(c.size()));
    else
      out += char(static_cast<unsigned char>(c.size()));
    for (int i : c) {
      if (ascii) {
        out += ' ';
        append_text(out, i);
      } else {
        append_little_endian(out, std::int32_t(i));
      }
    }
    append_face_attributes(out, f, ascii, attributes);
    if (ascii)
      out += '\n';
  }
  return out;
}

std::string off_text(const Mesh &mesh, const Face_attributes &attributes) {
  std::string out = "OFF\n" + std::to_string(mesh.number_of_vertices()) + " " +
                    std::to_string(mesh.number_of_faces()) + " 0\n";
  for (auto v : vertices(mesh)) {
    const Point &p = mesh.point(v);
    for (int i = 0; i < 3; ++i) {
      append_text(out, p[i]);
      out += i < 2 ? ' ' : '\n';
    }
  }
  const std::vector<int> number = vertex_numbers(mesh);
  for (auto f : faces(mesh)) {
    const std::vector<int> c = corners(mesh, f, number);
    append_text(out, int(c.size()));
    for (int i : c) {
      out += ' ';
      append_text(out, i);
    }
    if (attributes.colors) {
      const CGAL::IO::Color &color = (*attributes.colors)[std::size_t(f)];
      for (unsigned char channel : {color.red(), color.green(), color.blue()}) {
        out += ' ';
        append_text(out, int(channel));
      }
    }
    out += '\n';
  }
  return out;
}

std::string obj_text(const Mesh &mesh, const Face_attributes &attributes) {
  std::string out;
  for (auto v : vertices(mesh)) {
    const Point &p = mesh.point(v);
    out += 'v';
    for (int i = 0; i < 3; ++i) {
      out += ' ';
      append_text(out, p[i]);
    }
    out += '\n';
  }
  const Texture_coordinates *texture = attributes.texture;
  if (texture)
    for (const std::array<double, 2> &uv : texture->uv) {
      out += "vt ";
      append_text(out, uv[0]);
      out += ' ';
      append_text(out, uv[1]);
      out += '\n';
    }
  const std::vector<int> number = vertex_numbers(mesh);
  for (auto f : faces(mesh)) {
    out += 'f';
    const std::vector<int> c = corners(mesh, f, number);
    if (texture && c.size() != 3)
      throw std::runtime_error("texture coordinates are written for triangles only");
    for (std::size_t k = 0; k < c.size(); ++k) {
      out += ' ';
      append_text(out, c[k] + 1); // OBJ counts from 1
      if (texture) {
        out += '/';
        append_text(out, texture->corner[std::size_t(f)][k] + 1);
      }
    }
    out += '\n';
  }
  return out;
}

} // namespace

bool is_writable_mesh_extension(const std::string &extension) {
  return extension == ".ply" || extension == ".off" || extension == ".obj" || extension == ".stl";
}

std::string mesh_bytes(const std::string &extension, const Mesh &mesh, bool ascii,
                       const Face_attributes &attributes) {
  if (extension == ".ply")
    return ply_bytes(mesh, ascii, attributes);
  if (extension == ".off")
    return off_text(mesh, attributes);
  if (extension == ".obj")
    return obj_text(mesh, attributes);
  if (extension == ".stl") {
    std::ostringstream out(std::ios::out | std::ios::binary);
    if (!CGAL::IO::write_STL(out, mesh,
                             CGAL::parameters::use_binary_mode(!ascii).stream_precision(17)))
      throw std::runtime_error("CGAL's STL writer failed");
    return out.str();
  }
  throw Usage_error("cannot write a mesh as '" + extension +
                    "': the extension must be .ply, .off, .obj or .stl");
}

void write_mesh(const std::string &path, const Mesh &mesh, bool ascii,
                const Face_attributes &attributes) {
  Output_files output;
  output.add("output", path);
  output.write(path, mesh_bytes(extension_of(path), mesh, ascii, attributes));
  output.commit();
}

} // namespace msseg_tool
