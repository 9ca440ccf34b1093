// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
#include "render_png.h"

#include "chart_colors.h"

#include "osmesa_library.h"
#include "output_files.h"

#include <png.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>

namespace msseg_tool {

namespace {

using Vec3 = std::array<double, 3>;

double dot(const Vec3 &a, const Vec3 &b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
Vec3 cross(const Vec3 &a, const Vec3 &b) {
  return {{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}};
}
Vec3 normalized(const Vec3 &a) {
  const double n = std::sqrt(dot(a, a));
  return n > 0 ? Vec3{{a[0] / n, a[1] / n, a[2] / n}} : a;
}
Vec3 to_vec(const Point &p) {
  return {{p.x(), p.y(), p.z()}};
}

std::string trimmed(const std::string &s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos)
    return "";
  return s.substr(b, s.find_last_not_of(" \t") - b + 1);
}

bool parse_number(const std::string &token, double &value) {
  if (token.empty())
    return false;
  char *end = nullptr;
  value = std::strtod(token.c_str(), &end);
  return end == token.c_str() + token.size() && std::isfinite(value);
}

View view_towards(const Vec3 &direction, const Vec3 &up) {
  View v;
  v.direction = direction;
  v.up = up;
  // Looking along `up`, it cannot be drawn upwards: use the world axis most nearly across it
  // (z for y up), away from the eye, as a plan view does.
  const Vec3 d = normalized(direction), u = normalized(up);
  if (std::abs(dot(d, u)) > 0.99) {
    Vec3 across{{0, 0, 1}};
    for (const Vec3 &axis : {Vec3{{0, 0, 1}}, Vec3{{0, 1, 0}}, Vec3{{1, 0, 0}}})
      if (std::abs(dot(axis, u)) < 0.9) {
        across = axis;
        break;
      }
    v.up = dot(d, u) > 0 ? Vec3{{-across[0], -across[1], -across[2]}} : across;
  }
  return v;
}

/// The orthonormal frame of a view: x to the right, y up, z towards the eye.
struct Frame {
  Vec3 x, y, z;
};

Frame frame_of(const View &view) {
  Frame f;
  f.z = normalized(view.direction);
  f.x = normalized(cross(view.up, f.z));
  if (dot(f.x, f.x) < 0.5) // up parallel to the direction: pick any perpendicular
    f.x = normalized(cross(std::abs(f.z[0]) < 0.9 ? Vec3{{1, 0, 0}} : Vec3{{0, 1, 0}}, f.z));
  f.y = cross(f.z, f.x);
  return f;
}

/// Owns an OSMesa context bound to a client-side RGBA buffer.
class Offscreen_context {
public:
  Offscreen_context(int width, int height) : buffer_(std::size_t(4) * width * height) {
    // clang-format off
    const int attributes[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24,
                              OSMESA_STENCIL_BITS, 0, OSMESA_PROFILE, OSMESA_COMPAT_PROFILE, 0};
    // clang-format on
    context_ = osmesa().OSMesaCreateContextAttribs(attributes, nullptr);
    if (context_ == nullptr)
      throw std::runtime_error("cannot create an OSMesa (off-screen OpenGL) context");
    if (!osmesa().OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, width, height)) {
      osmesa().OSMesaDestroyContext(context_);
      throw std::runtime_error("cannot bind a " + std::to_string(width) + "x" +
                               std::to_string(height) + " OSMesa buffer");
    }
  }
  ~Offscreen_context() { osmesa().OSMesaDestroyContext(context_); }
  Offscreen_context(const Offscreen_context &) = delete;
  Offscreen_context &operator=(const Offscreen_context &) = delete;

  /// RGBA rows, bottom row first (OSMesa's default).
  const std::vector<unsigned char> &pixels() const { return buffer_; }

private:
  std::vector<unsigned char> buffer_;
  OSMesaContext context_ = nullptr;
};

/// The largest supersampling factor <= `wanted` that OSMesa can hold.
int feasible_supersampling(int width, int height, int wanted) {
  // OSMesa reports its limit only once a context is current; 16384 is llvmpipe's and
  // softpipe's, and memory is the practical bound before that.
  const long long max_side = 16384, max_pixels = 64LL * 1024 * 1024;
  int s = std::max(1, wanted);
  while (s > 1 && (width * s > max_side || height * s > max_side ||
                   (long long)width * s * height * s > max_pixels))
    --s;
  return s;
}

} // namespace

std::vector<View> parse_views(const std::string &list, const std::array<double, 3> &up) {
  if (!(dot(up, up) > 0))
    throw Usage_error("the up direction 0,0,0 has no direction");
  std::vector<std::string> tokens;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = list.find(',', start);
    tokens.push_back(trimmed(list.substr(start, comma - start)));
    if (comma == std::string::npos)
      break;
    start = comma + 1;
  }
  std::vector<View> views;
  for (std::size_t i = 0; i < tokens.size(); ++i) {
    std::string t = tokens[i];
    std::transform(t.begin(), t.end(), t.begin(), [](unsigned char c) { return std::tolower(c); });
    double x = 0;
    if (parse_number(t, x)) {
      double y = 0, z = 0;
      if (i + 2 >= tokens.size() || !parse_number(tokens[i + 1], y) ||
          !parse_number(tokens[i + 2], z))
        throw Usage_error("view '" + tokens[i] + "...' needs three numbers x,y,z");
      if (x == 0 && y == 0 && z == 0)
        throw Usage_error("view direction 0,0,0 has no direction");
      views.push_back(view_towards({{x, y, z}}, up));
      i += 2;
    } else if (t == "front") {
      views.push_back(view_towards({{0, 0, 1}}, up));
    } else if (t == "back") {
      views.push_back(view_towards({{0, 0, -1}}, up));
    } else if (t == "left") {
      views.push_back(view_towards({{-1, 0, 0}}, up));
    } else if (t == "right") {
      views.push_back(view_towards({{1, 0, 0}}, up));
    } else if (t == "top") {
      views.push_back(view_towards({{0, 1, 0}}, up));
    } else if (t == "bottom") {
      views.push_back(view_towards({{0, -1, 0}}, up));
    } else if (t == "iso") {
      views.push_back(view_towards({{1, 1, 1}}, up));
    } else if (t == "iso-back") {
      views.push_back(view_towards({{-1, 1, -1}}, up));
    } else {
      throw Usage_error("unknown view '" + tokens[i] +
                        "' (use front, back, left, right, top, bottom, iso, iso-back or x,y,z)");
    }
  }
  return views;
}

namespace {

void check_render_input(const Mesh &mesh, const std::vector<CGAL::IO::Color> &face_color,
                        const std::vector<std::size_t> &face_group, const Render_options &options) {
  if (mesh.has_garbage())
    throw std::invalid_argument("render_mesh: the mesh has garbage; call collect_garbage()");
  if (face_color.size() < num_faces(mesh) ||
      (!face_group.empty() && face_group.size() < num_faces(mesh)))
    throw std::invalid_argument("render_mesh: fewer face colours or groups than faces");
  if (options.width <= 0 || options.height <= 0 || options.views.empty())
    throw std::invalid_argument("render_mesh: empty image or no views");
  if (options.width < int(options.views.size()))
    throw std::invalid_argument("render_mesh: fewer pixel columns than views");
}

/// The mesh as OpenGL draws it: unshared vertices (three per face) so that each face keeps its
/// own flat colour, the face normals, and a bounding sphere.
struct Flat_mesh {
  std::vector<double> triangle_xyz;
  std::vector<Vec3> face_normal;
  Vec3 centre;
  double radius = 1;
};

Flat_mesh flat_mesh(const Mesh &mesh) {
  Flat_mesh flat;
  flat.face_normal.resize(num_faces(mesh));
  flat.triangle_xyz.reserve(9 * num_faces(mesh));
  Vec3 lo{{std::numeric_limits<double>::max(), std::numeric_limits<double>::max(),
           std::numeric_limits<double>::max()}};
  Vec3 hi{{-lo[0], -lo[1], -lo[2]}};
  for (auto v : vertices(mesh))
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], mesh.point(v)[k]);
      hi[k] = std::max(hi[k], mesh.point(v)[k]);
    }
  for (auto f : faces(mesh)) {
    Vec3 p[3];
    int k = 0;
    for (auto v : vertices_around_face(halfedge(f, mesh), mesh)) {
      if (k < 3)
        p[k] = to_vec(mesh.point(v));
      ++k;
    }
    if (k != 3)
      throw std::invalid_argument("render_mesh: the mesh has non-triangle faces");
    for (int i = 0; i < 3; ++i)
      flat.triangle_xyz.insert(flat.triangle_xyz.end(), p[i].begin(), p[i].end());
    flat.face_normal[std::size_t(f)] =
        normalized(cross({{p[1][0] - p[0][0], p[1][1] - p[0][1], p[1][2] - p[0][2]}},
                         {{p[2][0] - p[0][0], p[2][1] - p[0][1], p[2][2] - p[0][2]}}));
  }
  flat.centre = Vec3{{(lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, (lo[2] + hi[2]) / 2}};
  double radius = 0;
  for (auto v : vertices(mesh)) {
    const Vec3 p = to_vec(mesh.point(v));
    const Vec3 d{{p[0] - flat.centre[0], p[1] - flat.centre[1], p[2] - flat.centre[2]}};
    radius = std::max(radius, std::sqrt(dot(d, d)));
  }
  flat.radius = radius > 0 ? radius : 1;
  return flat;
}

void append_edge(const Mesh &mesh, Mesh::Edge_index e, std::vector<double> &out) {
  for (auto v : {source(e, mesh), target(e, mesh)}) {
    const Point &p = mesh.point(v);
    out.insert(out.end(), {p.x(), p.y(), p.z()});
  }
}

/// the edges between two faces of different groups, as line end points.
std::vector<double> boundary_lines(const Mesh &mesh, const std::vector<std::size_t> &face_group) {
  std::vector<double> boundary_xyz;
  for (auto e : edges(mesh)) {
    const auto h = halfedge(e, mesh);
    if (!is_border_edge(h, mesh) && face_group[std::size_t(face(h, mesh))] !=
                                        face_group[std::size_t(face(opposite(h, mesh), mesh))])
      append_edge(mesh, e, boundary_xyz);
  }
  return boundary_xyz;
}

/// Where the views go: one scale for all views, so that side-by-side views compare; each view
/// is centred on the mesh's projection.
struct View_layout {
  std::vector<Frame> frames;
  std::vector<std::array<double, 4>> extents; // projected x/y bounding box per view
  double pixels_per_unit = std::numeric_limits<double>::max();
  int column_width = 0;
  /// the pixel width of view `i`: the last takes what the others leave.
  int width(int i, int total) const {
    const int n = int(frames.size());
    return i + 1 < n ? column_width : total - column_width * (n - 1);
  }
};

View_layout layout_views(const Mesh &mesh, const Render_options &options, double radius) {
  const int n_views = int(options.views.size());
  const double margin = 0.04;
  View_layout layout;
  layout.column_width = options.width / n_views;
  for (int i = 0; i < n_views; ++i) {
    layout.frames.push_back(frame_of(options.views[std::size_t(i)]));
    std::array<double, 4> box{
        {std::numeric_limits<double>::max(), -std::numeric_limits<double>::max(),
         std::numeric_limits<double>::max(), -std::numeric_limits<double>::max()}};
    for (auto v : vertices(mesh)) {
      const Vec3 p = to_vec(mesh.point(v));
      const double x = dot(layout.frames.back().x, p), y = dot(layout.frames.back().y, p);
      box = {{std::min(box[0], x), std::max(box[1], x), std::min(box[2], y), std::max(box[3], y)}};
    }
    layout.extents.push_back(box);
  }
  for (int i = 0; i < n_views; ++i) {
    const auto &box = layout.extents[std::size_t(i)];
    const int w = layout.width(i, options.width);
    const double bw = std::max(box[1] - box[0], 1e-9 * radius);
    const double bh = std::max(box[3] - box[2], 1e-9 * radius);
    layout.pixels_per_unit = std::min({layout.pixels_per_unit, w * (1 - 2 * margin) / bw,
                                       options.height * (1 - 2 * margin) / bh});
  }
  return layout;
}

/// sets the viewport, projection and model view of view `i` at supersampling `ss`.
void set_view(const View_layout &layout, int i, const Flat_mesh &flat,
              const Render_options &options, int ss) {
  const Frame &fr = layout.frames[std::size_t(i)];
  const int w = layout.width(i, options.width);
  osmesa().glViewport(layout.column_width * i * ss, 0, w * ss, options.height * ss);
  osmesa().glMatrixMode(GL_PROJECTION);
  osmesa().glLoadIdentity();
  const auto &box = layout.extents[std::size_t(i)];
  const double cx = (box[0] + box[1]) / 2, cy = (box[2] + box[3]) / 2;
  const double hx = w / (2 * layout.pixels_per_unit),
               hy = options.height / (2 * layout.pixels_per_unit);
  const double cz = dot(fr.z, flat.centre);
  osmesa().glOrtho(cx - hx, cx + hx, cy - hy, cy + hy, -cz - 1.01 * flat.radius,
                   -cz + 1.01 * flat.radius);
  osmesa().glMatrixMode(GL_MODELVIEW);
  // World to eye: the rows of the frame (OpenGL wants column-major).
  const double m[16] = {fr.x[0], fr.y[0], fr.z[0], 0, fr.x[1], fr.y[1], fr.z[1], 0,
                        fr.x[2], fr.y[2], fr.z[2], 0, 0,       0,       0,       1};
  osmesa().glLoadMatrixd(m);
}

/// the colour of each of the three vertices of every face, shaded for the view `fr`.
void shade_faces(const Flat_mesh &flat, const std::vector<CGAL::IO::Color> &face_color,
                 const Frame &fr, std::vector<unsigned char> &triangle_rgb) {
  // A light from the upper left of the eye, so that faces facing the viewer differ by tilt.
  const Vec3 light = normalized(
      {{-0.35 * fr.x[0] + 0.45 * fr.y[0] + fr.z[0], -0.35 * fr.x[1] + 0.45 * fr.y[1] + fr.z[1],
        -0.35 * fr.x[2] + 0.45 * fr.y[2] + fr.z[2]}});
  for (std::size_t fi = 0; fi < flat.face_normal.size(); ++fi) {
    // |n.l|: open meshes and inconsistent orientations still shade from either side.
    const double shade = 0.3 + 0.7 * std::abs(dot(flat.face_normal[fi], light));
    const CGAL::IO::Color &c = face_color[fi];
    const unsigned char rgb[3] = {(unsigned char)std::lround(c.red() * shade),
                                  (unsigned char)std::lround(c.green() * shade),
                                  (unsigned char)std::lround(c.blue() * shade)};
    for (int k = 0; k < 3; ++k)
      std::memcpy(&triangle_rgb[9 * fi + 3 * k], rgb, 3);
  }
}

/// the border edges and the edges between a front- and a back-facing face of the view `fr`.
std::vector<double> silhouette_lines(const Mesh &mesh, const Flat_mesh &flat, const Frame &fr) {
  std::vector<double> silhouette_xyz;
  for (auto e : edges(mesh)) {
    const auto h = halfedge(e, mesh);
    if (is_border_edge(h, mesh) ||
        (dot(flat.face_normal[std::size_t(face(h, mesh))], fr.z) > 0) !=
            (dot(flat.face_normal[std::size_t(face(opposite(h, mesh), mesh))], fr.z) > 0))
      append_edge(mesh, e, silhouette_xyz);
  }
  return silhouette_xyz;
}

/// A texture and the UV of each vertex of `Flat_mesh::triangle_xyz` (two per vertex).
struct Flat_texture {
  const Rgb_image *image = nullptr;
  std::vector<double> triangle_uv;
};

void draw_triangles(const Flat_mesh &flat, const std::vector<unsigned char> &triangle_rgb,
                    const Flat_texture *texture = nullptr) {
  // Faces pushed back a little so that lines on them pass the depth test.
  osmesa().glEnable(GL_POLYGON_OFFSET_FILL);
  osmesa().glPolygonOffset(1.f, 1.f);
  osmesa().glEnableClientState(GL_COLOR_ARRAY);
  osmesa().glVertexPointer(3, GL_DOUBLE, 0, flat.triangle_xyz.data());
  osmesa().glColorPointer(3, GL_UNSIGNED_BYTE, 0, triangle_rgb.data());
  if (texture) { // the shade (a grey per face) modulates the texture
    osmesa().glEnable(GL_TEXTURE_2D);
    osmesa().glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    osmesa().glTexCoordPointer(2, GL_DOUBLE, 0, texture->triangle_uv.data());
  }
  osmesa().glDrawArrays(GL_TRIANGLES, 0, GLsizei(flat.triangle_xyz.size() / 3));
  if (texture) {
    osmesa().glDisableClientState(GL_TEXTURE_COORD_ARRAY);
    osmesa().glDisable(GL_TEXTURE_2D);
  }
  osmesa().glDisableClientState(GL_COLOR_ARRAY);
  osmesa().glDisable(GL_POLYGON_OFFSET_FILL);
}

/// uploads `image` as the current 2-D texture, sampled nearest, modulating the face colour.
unsigned int upload_texture(const Rgb_image &image) {
  GLuint name = 0;
  osmesa().glGenTextures(1, &name);
  osmesa().glBindTexture(GL_TEXTURE_2D, name);
  osmesa().glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  osmesa().glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  osmesa().glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  osmesa().glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  osmesa().glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  osmesa().glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  // Rows of Rgb_image run top to bottom; OpenGL's t = 0 is the first row: v up means the
  // image's last row is t = 0.
  std::vector<unsigned char> rows(image.rgb.size());
  const std::size_t stride = std::size_t(3) * image.width;
  for (int y = 0; y < image.height; ++y)
    std::copy_n(&image.rgb[stride * y], stride, &rows[stride * (image.height - 1 - y)]);
  osmesa().glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, image.width, image.height, 0, GL_RGB,
                        GL_UNSIGNED_BYTE, rows.data());
  return name;
}

void draw_lines(const std::vector<const std::vector<double> *> &all_lines,
                const Render_options &options, int ss) {
  osmesa().glLineWidth(float(std::max(1.0, options.line_width * ss)));
  osmesa().glColor3ub(options.line_color.red(), options.line_color.green(),
                      options.line_color.blue());
  for (const std::vector<double> *lines : all_lines) {
    if (lines->empty())
      continue;
    osmesa().glVertexPointer(3, GL_DOUBLE, 0, lines->data());
    osmesa().glDrawArrays(GL_LINES, 0, GLsizei(lines->size() / 3));
  }
}

/// box-filters `px` (W x H, RGBA, rows bottom to top as OSMesa gives them) down by `ss`.
Rgb_image downsampled(const std::vector<unsigned char> &px, int width, int height, int ss) {
  const int W = width * ss, H = height * ss;
  Rgb_image image;
  image.width = width;
  image.height = height;
  image.rgb.resize(std::size_t(3) * image.width * image.height);
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x)
      for (int c = 0; c < 3; ++c) {
        int sum = 0;
        for (int dy = 0; dy < ss; ++dy)
          for (int dx = 0; dx < ss; ++dx) {
            const int row = H - 1 - (y * ss + dy), col = x * ss + dx;
            sum += px[4 * (std::size_t(row) * W + col) + c];
          }
        image.rgb[3 * (std::size_t(y) * image.width + x) + c] =
            (unsigned char)((sum + ss * ss / 2) / (ss * ss));
      }
  return image;
}

} // namespace

namespace {

Rgb_image render_flat_or_textured(const Mesh &mesh, const std::vector<CGAL::IO::Color> &face_color,
                                  const std::vector<std::size_t> &face_group,
                                  const Render_options &options, Flat_texture *texture) {
  check_render_input(mesh, face_color, face_group, options);
  const int ss = feasible_supersampling(options.width, options.height, options.supersampling);
  Offscreen_context context(options.width * ss, options.height * ss);
  const Flat_mesh flat = flat_mesh(mesh);
  const std::vector<double> boundary_xyz = options.chart_boundaries && !face_group.empty()
                                               ? boundary_lines(mesh, face_group)
                                               : std::vector<double>();
  const View_layout layout = layout_views(mesh, options, flat.radius);

  osmesa().glClearColor(options.background.red() / 255.f, options.background.green() / 255.f,
                        options.background.blue() / 255.f, 1.f);
  osmesa().glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  osmesa().glEnable(GL_DEPTH_TEST);
  osmesa().glDepthFunc(GL_LEQUAL);
  osmesa().glDisable(GL_LIGHTING); // shading is computed here per face: exact, two-sided Lambert
  osmesa().glDisable(GL_CULL_FACE);
  osmesa().glShadeModel(GL_FLAT);
  osmesa().glEnableClientState(GL_VERTEX_ARRAY);

  GLuint texture_name = 0;
  if (texture)
    texture_name = upload_texture(*texture->image);
  std::vector<unsigned char> triangle_rgb(9 * num_faces(mesh));
  for (int i = 0; i < int(layout.frames.size()); ++i) {
    const Frame &fr = layout.frames[std::size_t(i)];
    set_view(layout, i, flat, options, ss);
    shade_faces(flat, face_color, fr, triangle_rgb);
    draw_triangles(flat, triangle_rgb, texture);
    const std::vector<double> silhouette_xyz =
        options.silhouette ? silhouette_lines(mesh, flat, fr) : std::vector<double>();
    draw_lines({&boundary_xyz, &silhouette_xyz}, options, ss);
  }
  osmesa().glFinish();
  if (texture)
    osmesa().glDeleteTextures(1, &texture_name);
  if (const GLenum error = osmesa().glGetError(); error != GL_NO_ERROR)
    throw std::runtime_error("OpenGL error " + std::to_string(error) + " while rendering");
  return downsampled(context.pixels(), options.width, options.height, ss);
}

} // namespace

Rgb_image render_mesh(const Mesh &mesh, const std::vector<CGAL::IO::Color> &face_color,
                      const std::vector<std::size_t> &face_group, const Render_options &options) {
  return render_flat_or_textured(mesh, face_color, face_group, options, nullptr);
}

Rgb_image render_textured_mesh(const Mesh &mesh,
                               const std::vector<std::array<std::array<double, 2>, 3>> &corner_uv,
                               const Rgb_image &texture, const Render_options &options) {
  if (corner_uv.size() < num_faces(mesh))
    throw std::invalid_argument("render_textured_mesh: fewer corner UVs than faces");
  if (texture.width <= 0 || texture.height <= 0)
    throw std::invalid_argument("render_textured_mesh: an empty texture");
  Flat_texture flat_texture;
  flat_texture.image = &texture;
  flat_texture.triangle_uv.reserve(6 * num_faces(mesh));
  for (auto f : faces(mesh)) // the order of flat_mesh()'s vertices
    for (const std::array<double, 2> &uv : corner_uv[std::size_t(f)])
      flat_texture.triangle_uv.insert(flat_texture.triangle_uv.end(), uv.begin(), uv.end());
  const std::vector<CGAL::IO::Color> white(num_faces(mesh), CGAL::IO::Color(255, 255, 255));
  return render_flat_or_textured(mesh, white, {}, options, &flat_texture);
}

std::string png_bytes(const Rgb_image &image) {
  png_image png;
  std::memset(&png, 0, sizeof(png));
  png.version = PNG_IMAGE_VERSION;
  png.width = png_uint_32(image.width);
  png.height = png_uint_32(image.height);
  png.format = PNG_FORMAT_RGB;
  png_alloc_size_t size = 0; // the first call measures, the second writes
  if (!png_image_write_to_memory(&png, nullptr, &size, 0, image.rgb.data(), 0, nullptr))
    throw std::runtime_error(std::string("libpng cannot encode the image: ") + png.message);
  std::string bytes(size, '\0');
  if (!png_image_write_to_memory(&png, bytes.data(), &size, 0, image.rgb.data(), 0, nullptr))
    throw std::runtime_error(std::string("libpng cannot encode the image: ") + png.message);
  bytes.resize(size);
  return bytes;
}

void write_png(const Rgb_image &image, const std::string &png_path) {
  Output_files output;
  output.add("output", png_path);
  output.write(png_path, png_bytes(image));
  output.commit();
}

Rgb_image render_segmentation(const Mesh &mesh, const std::vector<std::size_t> &face_chart,
                              std::size_t number_of_charts, const Render_options &options) {
  if (face_chart.size() < num_faces(mesh))
    throw std::invalid_argument("render_segmentation: fewer chart ids than faces");
  for (auto f : faces(mesh))
    if (face_chart[std::size_t(f)] >= number_of_charts)
      throw std::invalid_argument("render_segmentation: chart id out of range");
  const std::vector<CGAL::IO::Color> colors = chart_colors(mesh, face_chart, number_of_charts);
  std::vector<CGAL::IO::Color> face_color(num_faces(mesh));
  for (auto f : faces(mesh))
    face_color[std::size_t(f)] = colors[face_chart[std::size_t(f)]];
  return render_mesh(mesh, face_color, face_chart, options);
}

Rgb_image side_by_side(const std::vector<Rgb_image> &images) {
  Rgb_image all;
  if (images.empty())
    return all;
  all.height = images.front().height;
  for (const Rgb_image &image : images) {
    if (image.height != all.height)
      throw std::invalid_argument("side_by_side: images of different heights");
    all.width += image.width;
  }
  all.rgb.resize(std::size_t(3) * all.width * all.height);
  int x0 = 0;
  for (const Rgb_image &image : images) {
    for (int y = 0; y < all.height; ++y)
      std::copy_n(&image.rgb[std::size_t(3) * y * image.width], 3 * image.width,
                  &all.rgb[3 * (std::size_t(y) * all.width + x0)]);
    x0 += image.width;
  }
  return all;
}

} // namespace msseg_tool
