// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// msseg render on a unit cube whose six sides are six charts: the PNG is read back with libpng
// and checked for size, background, chart colours, and lines exactly on chart boundaries.
#define BOOST_TEST_MODULE test_tool_render
#include <boost/test/unit_test.hpp>

#include "../src/chart_colors.h"

#include <png.h>
#include <sys/wait.h>

#include <array>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

namespace fs = std::filesystem;

namespace {

const double cube_points[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                                  {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
// Two triangles per side, outward-oriented: -z, +z, -y, +y, +x, -x.
const int cube_faces[12][3] = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
                               {2, 3, 7}, {2, 7, 6}, {1, 2, 6}, {1, 6, 5}, {0, 4, 7}, {0, 7, 3}};
const std::vector<std::size_t> side_labels = {0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 5, 5};
enum Side { minus_z, plus_z, minus_y, plus_y, plus_x, minus_x };

struct Image {
  int width = 0, height = 0;
  std::vector<unsigned char> rgb;
  std::array<int, 3> at(int x, int y) const {
    const unsigned char *p = &rgb[3 * (std::size_t(y) * width + x)];
    return {{p[0], p[1], p[2]}};
  }
};

Image read_png(const fs::path &path) {
  png_image png;
  std::memset(&png, 0, sizeof(png));
  png.version = PNG_IMAGE_VERSION;
  BOOST_REQUIRE_MESSAGE(png_image_begin_read_from_file(&png, path.c_str()),
                        "cannot read " << path << ": " << png.message);
  png.format = PNG_FORMAT_RGB;
  Image image;
  image.width = int(png.width);
  image.height = int(png.height);
  image.rgb.resize(PNG_IMAGE_SIZE(png));
  BOOST_REQUIRE(png_image_finish_read(&png, nullptr, image.rgb.data(), 0, nullptr));
  return image;
}

/// A scratch folder with the cube as OFF and its side labels as .seg.
struct Cube_files {
  fs::path dir = fs::temp_directory_path() / ("msseg_test_render_" + std::to_string(getpid()));
  fs::path off = dir / "cube.off";
  fs::path seg = dir / "cube.seg";

  Cube_files() {
    fs::create_directories(dir);
    std::ofstream out(off);
    out << "OFF\n8 12 0\n";
    for (const auto &p : cube_points)
      out << p[0] << ' ' << p[1] << ' ' << p[2] << '\n';
    for (const auto &f : cube_faces)
      out << "3 " << f[0] << ' ' << f[1] << ' ' << f[2] << '\n';
    write_seg(seg, side_labels);
  }
  ~Cube_files() { fs::remove_all(dir); }

  static void write_seg(const fs::path &path, const std::vector<std::size_t> &labels) {
    std::ofstream out(path);
    for (std::size_t l : labels)
      out << l << '\n';
  }
  static void write_text(const fs::path &path, const std::string &text) {
    std::ofstream(path) << text;
  }
};

/// runs `msseg render ARGS`, stderr to `err` if given; returns the exit status.
int run_render(const std::string &args, const fs::path &err = "/dev/null") {
  const std::string command = std::string("\"") + MSSEG_TOOL_PATH + "\" render " + args +
                              " >/dev/null 2>\"" + err.string() + "\"";
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string quoted(const fs::path &p) {
  return "\"" + p.string() + "\"";
}

/// the colours chart_colors() gives the six sides, from the same mesh built in memory.
std::vector<CGAL::IO::Color> side_colors() {
  msseg_tool::Mesh mesh;
  std::vector<msseg_tool::Mesh::Vertex_index> v;
  for (const auto &p : cube_points)
    v.push_back(mesh.add_vertex(msseg_tool::Point(p[0], p[1], p[2])));
  for (const auto &f : cube_faces)
    mesh.add_face(v[f[0]], v[f[1]], v[f[2]]);
  return msseg_tool::chart_colors(mesh, side_labels, 6);
}

/// true when `pixel` is `color` scaled by some Lambert factor in [0.25, 1] (within rounding).
bool is_shade_of(const std::array<int, 3> &pixel, const CGAL::IO::Color &color) {
  const double c[3] = {double(color.red()), double(color.green()), double(color.blue())};
  const double k = (pixel[0] * c[0] + pixel[1] * c[1] + pixel[2] * c[2]) /
                   (c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
  if (k < 0.25 || k > 1.01)
    return false;
  for (int i = 0; i < 3; ++i)
    if (std::abs(pixel[i] - k * c[i]) > 3.0)
      return false;
  return true;
}

bool is_background(const std::array<int, 3> &p) {
  return p[0] == 255 && p[1] == 255 && p[2] == 255;
}

/// the share of pixels in columns [x0, x1) that are a shade of `color`.
double share_of_color(const Image &image, int x0, int x1, const CGAL::IO::Color &color) {
  std::size_t n = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = x0; x < x1; ++x)
      n += is_shade_of(image.at(x, y), color);
  return double(n) / (double(x1 - x0) * image.height);
}

/// pixels of `lined` clearly darker than in `plain` (no channel brighter, 60 levels darker in sum).
std::size_t darker_pixels(const Image &lined, const Image &plain, int x0, int x1) {
  std::size_t n = 0;
  for (int y = 0; y < lined.height; ++y)
    for (int x = x0; x < x1; ++x) {
      const auto a = lined.at(x, y), b = plain.at(x, y);
      n += a[0] <= b[0] && a[1] <= b[1] && a[2] <= b[2] &&
           (b[0] + b[1] + b[2]) - (a[0] + a[1] + a[2]) >= 60;
    }
  return n;
}

std::size_t line_count(const fs::path &path) {
  std::ifstream in(path);
  std::size_t n = 0;
  for (std::string line; std::getline(in, line);)
    ++n;
  return n;
}

} // namespace

BOOST_AUTO_TEST_CASE(render_cube_size_background_and_chart_colours) {
  Cube_files files;
  const fs::path png = files.dir / "cube.png";
  BOOST_REQUIRE_EQUAL(run_render(quoted(files.off) + " " + quoted(files.seg) + " -o " +
                                 quoted(png) + " --views front,iso --size 400x200"),
                      0);
  const Image image = read_png(png);
  BOOST_TEST(image.width == 400);
  BOOST_TEST(image.height == 200);
  for (const auto &[x, y] : {std::pair{0, 0}, {399, 0}, {0, 199}, {399, 199}, {199, 100}})
    BOOST_TEST(is_background(image.at(x, y)), "pixel " << x << "," << y << " is not background");

  const std::vector<CGAL::IO::Color> colors = side_colors();
  // Front view (left half): only the +z side, filling its middle.
  for (const auto &[x, y] : {std::pair{70, 70}, {130, 70}, {70, 130}, {130, 130}})
    BOOST_TEST(is_shade_of(image.at(x, y), colors[plus_z]), "pixel " << x << "," << y);
  BOOST_TEST(share_of_color(image, 0, 200, colors[plus_z]) > 0.25);
  // Iso view (right half, from (1,1,1)): the +x, +y and +z sides and none of the others.
  for (Side s : {plus_x, plus_y, plus_z})
    BOOST_TEST(share_of_color(image, 200, 400, colors[s]) > 0.1, "side " << s);
  for (Side s : {minus_x, minus_y, minus_z})
    BOOST_TEST(share_of_color(image, 200, 400, colors[s]) == 0.0, "side " << s);
}

BOOST_AUTO_TEST_CASE(render_cube_lines_on_chart_boundaries_only) {
  Cube_files files;
  const fs::path lined = files.dir / "lined.png", plain = files.dir / "plain.png",
                 split = files.dir / "split.png", split_seg = files.dir / "split.seg";
  const std::string common = " --views front,iso --size 400x200";
  BOOST_REQUIRE_EQUAL(
      run_render(quoted(files.off) + " " + quoted(files.seg) + " -o " + quoted(lined) + common), 0);
  BOOST_REQUIRE_EQUAL(run_render(quoted(files.off) + " " + quoted(files.seg) + " -o " +
                                 quoted(plain) + common + " --no-boundaries --no-silhouette"),
                      0);
  // The same, but the two triangles of the +z side in two charts.
  std::vector<std::size_t> labels = side_labels;
  labels[3] = 6;
  Cube_files::write_seg(split_seg, labels);
  BOOST_REQUIRE_EQUAL(
      run_render(quoted(files.off) + " " + quoted(split_seg) + " -o " + quoted(split) + common), 0);
  const Image a = read_png(lined), b = read_png(plain), c = read_png(split);

  // Front view: the silhouette square is dark; the diagonal inside the +z chart (through the
  // centre) is not drawn, until the two triangles are different charts.
  BOOST_TEST(darker_pixels(a, b, 0, 200) > 4 * 100);
  BOOST_TEST(a.at(100, 100) == b.at(100, 100));
  BOOST_TEST(darker_pixels(c, b, 0, 200) > darker_pixels(a, b, 0, 200) + 100);
  // Iso view: the three boundaries between visible sides plus the hexagonal silhouette.
  BOOST_TEST(darker_pixels(a, b, 200, 400) > 6 * 60 + 3 * 50);
  // Away from the lines the images agree: lines are thin.
  BOOST_TEST(a.at(70, 70) == b.at(70, 70));
}

BOOST_AUTO_TEST_CASE(render_single_colour_without_labels) {
  Cube_files files;
  const fs::path png = files.dir / "grey.png";
  BOOST_REQUIRE_EQUAL(run_render(quoted(files.off) + " -o " + quoted(png) +
                                 " --views 0,0,1 --size 64x32 --color 200,100,50"),
                      0);
  const Image image = read_png(png);
  BOOST_TEST(image.width == 64);
  BOOST_TEST(image.height == 32);
  BOOST_TEST(is_shade_of(image.at(32, 16), CGAL::IO::Color(200, 100, 50)));
  BOOST_TEST(is_shade_of(image.at(40, 22), CGAL::IO::Color(200, 100, 50)));
  BOOST_TEST(is_background(image.at(63, 0)));
}

BOOST_AUTO_TEST_CASE(render_panels_side_by_side) {
  Cube_files files;
  const fs::path png = files.dir / "panels.png";
  // Panel 1: the cube's charts; panel 2: the same cube in one colour.
  BOOST_REQUIRE_EQUAL(run_render(quoted(files.off) + " " + quoted(files.seg) + " " +
                                 quoted(files.off) + " -o " + quoted(png) +
                                 " --views front --size 300x100 --color 200,100,50"),
                      0);
  const Image image = read_png(png);
  BOOST_TEST(image.width == 300);
  BOOST_TEST(image.height == 100);
  const std::vector<CGAL::IO::Color> colors = side_colors();
  BOOST_TEST(is_shade_of(image.at(75, 50), colors[plus_z]));
  BOOST_TEST(is_shade_of(image.at(225, 50), CGAL::IO::Color(200, 100, 50)));
  BOOST_TEST(is_background(image.at(150, 50)));
  BOOST_TEST(share_of_color(image, 150, 300, colors[plus_z]) == 0.0);
  // Labels with no mesh before them.
  BOOST_TEST(run_render(quoted(files.seg) + " " + quoted(files.off) + " -o " + quoted(png)) == 2);
}

BOOST_AUTO_TEST_CASE(render_rejects_bad_labels_with_exit_2_and_one_line) {
  Cube_files files;
  const fs::path png = files.dir / "bad.png", err = files.dir / "err.txt",
                 bad = files.dir / "bad.seg";
  const std::vector<std::string> bad_segs = {
      "0\n0\n1\n1\n2\n2\n3\n3\n4\n4\n5\n",       // 11 labels for 12 faces
      "0\n0\n1\n1\n2\n2\n3\n3\n4\n4\n5\n5\n5\n", // 13
      "0\n0\n1\n1\n2\nx\n3\n3\n4\n4\n5\n5\n",    // not a number
      "0\n0\n1\n1\n2\n-2\n3\n3\n4\n4\n5\n5\n",   // negative
      "0\n0\n1\n1\n2\n2.5\n3\n3\n4\n4\n5\n5\n",  // not an integer
      "0\n0\n1\n1\n2\n\n2\n3\n3\n4\n4\n5\n5\n",  // blank line inside
      ""};                                       // empty
  for (const std::string &text : bad_segs) {
    Cube_files::write_text(bad, text);
    BOOST_TEST(run_render(quoted(files.off) + " " + quoted(bad) + " -o " + quoted(png), err) == 2,
               "seg: " << text);
    BOOST_TEST(line_count(err) == 1u, "seg: " << text);
    BOOST_TEST(!fs::exists(png));
  }
  // Trailing blank lines are fine.
  Cube_files::write_text(bad, "0\n0\n1\n1\n2\n2\n3\n3\n4\n4\n5\n5\n\n");
  BOOST_TEST(run_render(quoted(files.off) + " " + quoted(bad) + " -o " + quoted(png)) == 0);
}

BOOST_AUTO_TEST_CASE(render_usage_errors_exit_2) {
  Cube_files files;
  const fs::path png = files.dir / "out.png", err = files.dir / "err.txt";
  const std::string in = quoted(files.off) + " " + quoted(files.seg);
  for (const std::string &args :
       {in, in + " -o " + quoted(png) + " --size 100", in + " -o " + quoted(png) + " --size 0x10",
        in + " -o " + quoted(png) + " --views sideways", in + " -o " + quoted(png) + " --views 1,2",
        in + " -o " + quoted(png) + " --bogus", in + " -o " + quoted(png) + " --up 0,0",
        in + " -o " + quoted(files.off), in + " -o " + quoted(files.seg),
        quoted(files.dir / "none.off") + " -o " + quoted(png)}) {
    BOOST_TEST(run_render(args, err) == 2, "args: " << args);
    BOOST_TEST(line_count(err) == 1u, "args: " << args);
  }
  BOOST_TEST(line_count(files.off) == 22u); // the input survived -o INPUT
}

BOOST_AUTO_TEST_CASE(render_help_documents_options) {
  Cube_files files;
  const fs::path out = files.dir / "help.txt";
  const std::string command =
      std::string("\"") + MSSEG_TOOL_PATH + "\" render --help >" + quoted(out);
  const int status = std::system(command.c_str());
  BOOST_REQUIRE(WIFEXITED(status));
  BOOST_TEST(WEXITSTATUS(status) == 0);
  std::ifstream in(out);
  std::stringstream text;
  text << in.rdbuf();
  for (const char *option :
       {"--output", "--views", "(=iso,iso-back)", "--size", "(=800x400)", "--up", "(=0,1,0)",
        "--line-width", "--no-boundaries", "--no-silhouette", "--color"})
    BOOST_TEST(text.str().find(option) != std::string::npos, "missing " << option);
}
