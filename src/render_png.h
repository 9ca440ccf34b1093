// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// Headless pictures of meshes and segmentations: flat Lambert-shaded faces, one colour per
// face, thin dark lines on chart boundaries and silhouettes, one or several orthographic views
// side by side, written to PNG. Drawing goes through OSMesa (Mesa's off-screen OpenGL, legacy
// fixed-function pipeline), so no display is needed. See doc/rendering.md.
#ifndef MSSEG_TOOL_RENDER_PNG_H
#define MSSEG_TOOL_RENDER_PNG_H

#include "mesh_io.h"

#include <CGAL/IO/Color.h>

#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace msseg_tool {

/// An orthographic camera: `direction` points from the mesh towards the eye, `up` is the
/// world direction drawn upwards (it need not be orthogonal to `direction`).
struct View {
  std::array<double, 3> direction{{0, 0, 1}};
  std::array<double, 3> up{{0, 1, 0}};
};

/// parses a comma-separated list of views: names (`front` +z, `back` -z, `left` -x, `right` +x,
/// `top` +y, `bottom` -y, `iso` (1,1,1), `iso-back` (-1,1,-1)) and/or explicit eye directions
/// given as three numbers, e.g. `front,iso,1,0.5,0`. Every view draws `up` upwards, except
/// views along `up`, which draw the world axis across it (z for y up) pointing away from the eye.
/// Throws `Usage_error` on a bad list.
std::vector<View> parse_views(const std::string &list,
                              const std::array<double, 3> &up = {{0, 1, 0}});

struct Render_options {
  int width = 800;  ///< of the whole image, in pixels; the views share it in equal columns
  int height = 400; ///< in pixels
  std::vector<View> views = parse_views("iso,iso-back");
  bool chart_boundaries = true; ///< lines on edges between faces of different charts
  bool silhouette = true;       ///< lines on the contour (front/back face changes) and borders
  double line_width = 1.0;      ///< in output pixels
  CGAL::IO::Color background{255, 255, 255};
  CGAL::IO::Color line_color{20, 20, 20};
  /// each output pixel averages `supersampling`^2 rendered samples (OSMesa has no multisampling).
  int supersampling = 3;
};

/// An 8-bit RGB image, rows top to bottom.
struct Rgb_image {
  int width = 0;
  int height = 0;
  std::vector<unsigned char> rgb; ///< 3 * width * height bytes
};

/// renders `mesh` with `face_color[f]` on face `f` (indexed by face index); lines separate faces
/// of different `face_group` values (pass an empty vector for no chart lines).
/// \pre `mesh` is a triangle mesh without garbage. Throws `std::runtime_error` if OSMesa fails.
Rgb_image render_mesh(const Mesh &mesh, const std::vector<CGAL::IO::Color> &face_color,
                      const std::vector<std::size_t> &face_group, const Render_options &options);

/// colours `face_chart[f]` in [0, number_of_charts - 1] (for each face index `f`) with
/// `chart_colors()` and renders it with lines on chart boundaries.
Rgb_image render_segmentation(const Mesh &mesh, const std::vector<std::size_t> &face_chart,
                              std::size_t number_of_charts, const Render_options &options);

/// renders `mesh` with `texture` mapped through `corner_uv` (for each face, by face index, the
/// UV of its corners in the order of `vertices_around_face(halfedge(f))`, in [0, 1]^2 with v
/// up), shaded as `render_mesh()` shades, with silhouette lines only. Texels are not filtered
/// (nearest), so that seams and stretch show as they are.
Rgb_image render_textured_mesh(const Mesh &mesh,
                               const std::vector<std::array<std::array<double, 2>, 3>> &corner_uv,
                               const Rgb_image &texture, const Render_options &options);

/// places images of equal height next to each other, left to right.
Rgb_image side_by_side(const std::vector<Rgb_image> &images);

/// the PNG file of `image`; throws `std::runtime_error` when libpng fails.
std::string png_bytes(const Rgb_image &image);

/// writes `image` to `png_path` alone, atomically (`Output_files`). A run with several
/// outputs adds them all to one `Output_files` and writes `png_bytes()`.
void write_png(const Rgb_image &image, const std::string &png_path);

} // namespace msseg_tool

#endif
