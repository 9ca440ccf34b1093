// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// The random turned and prismatic parts of issue 27. Sizes are in millimetres, parts 20 to 150
// long, except the cuts (chamfers, fillets, rounds, grooves, counterbores, pocket depths): they
// are drawn in mean edges of the part densified to its face count, so that each is one to three
// rows of triangles whatever the part's size.
#include "quality_part_builder.h"

#include <CGAL/Polygon_2_algorithms.h>
#include <CGAL/Random.h>
#include <CGAL/number_utils.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <optional>
#include <sstream>

namespace quality {

using namespace parts;

namespace {

// The seed of part `index` of `kind`. CGAL::Random (rand48) seeded with consecutive numbers
// draws numbers in arithmetic progression across the seeds, so that parts 1, 4, 7, ... came
// out alike; a splitmix64 finalizer spreads the seeds.
unsigned part_seed(unsigned index, unsigned kind) {
  std::uint64_t z = index + 0x9E3779B97F4A7C15ull * kind;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return unsigned((z ^ (z >> 31)) >> 33);
}

double uniform(CGAL::Random &random, double low, double high) {
  return random.get_double(low, high);
}

bool chance(CGAL::Random &random, double p) {
  return random.get_double() < p;
}

// A CAD export's chord tolerance, drawn per part, log-uniform from 0.02 to 0.3 mm: 16 to 48
// segments per circle on these parts (the ends clamp).
double draw_chord_tolerance(CGAL::Random &random) {
  return 0.02 * std::pow(15., random.get_double());
}

// What a part has, for its description.
struct Feature_tally {
  int chamfers = 0, rounds = 0, fillets = 0, grooves = 0;
  void count(const Corner &c, bool concave) {
    if (c.kind == Corner::chamfer)
      ++chamfers;
    else if (c.kind == Corner::round)
      ++(concave ? fillets : rounds);
  }
  std::string text() const {
    std::ostringstream out;
    auto item = [&](int n, const char *what) {
      if (n > 0)
        out << ", " << n << " " << what;
    };
    item(chamfers, "chamfers");
    item(rounds, "rounds");
    item(fillets, "fillets");
    item(grooves, "grooves");
    return out.str();
  }
};

// A corner cut: a chamfer with probability `p_chamfer`, else a round with `p_round`, else
// sharp; its size drawn from [low, high].
Corner drawn_corner(CGAL::Random &random, const Point_2 &p, double p_chamfer, double p_round,
                    double low, double high) {
  Corner c{p};
  const double u = random.get_double();
  if (high < low || high < 0.6)
    return c;
  if (u < p_chamfer)
    c.kind = Corner::chamfer;
  else if (u < p_chamfer + p_round)
    c.kind = Corner::round;
  else
    return c;
  c.size = uniform(random, low, high);
  return c;
}

// The path of `corners`, its cuts shrunk until they fit (then dropped).
Path fitted_path(const std::vector<Corner> &corners, bool closed) {
  for (double factor : {1., 0.6, 0.36}) {
    try {
      return cut_corners(scaled_cuts(corners, factor), closed);
    } catch (const Cuts_do_not_fit &) {
    }
  }
  return cut_corners(scaled_cuts(corners, 0), closed);
}

// Cuts are drawn from 1.2 to 2.4 mean edges of the densified part: one to three rows of
// triangles, as fine as a feature can be and still be seen through noise.
constexpr double least_cut = 1.2, widest_cut = 2.4;

// The mean edge of a surface of `area` remeshed to `faces` about equilateral triangles (of area
// sqrt(3)/4 L^2).
double mean_edge_for(double area, std::size_t faces) {
  return std::sqrt(4 * area / (std::sqrt(3.) * double(faces)));
}

std::string millimetres(double x) {
  std::ostringstream out;
  out.precision(3);
  out << x;
  return out.str();
}

} // namespace

Generated_part turned_part(unsigned index, Tessellation tessellation) {
  CGAL::Random random(part_seed(index, 1));
  const double chord = draw_chord_tolerance(random);
  const std::size_t target = std::size_t(random.get_int(8000, 15001));
  const int sections = random.get_int(2, 6);
  std::vector<double> radius{uniform(random, 9, 22)}, length;
  for (int i = 1; i < sections; ++i) {
    const double step = uniform(random, 3, 7);
    double r = radius.back() + (chance(random, 0.5) ? step : -step);
    if (r < 7)
      r = radius.back() + step;
    if (r > 28)
      r = radius.back() - step;
    radius.push_back(r);
  }
  std::vector<double> z{0};
  for (int i = 0; i < sections; ++i) {
    length.push_back(uniform(random, 10, 30));
    z.push_back(z.back() + length.back());
  }
  const double top = z.back(), thinnest = *std::min_element(radius.begin(), radius.end());
  enum { no_bore, through_bore, blind_bore } bore = no_bore;
  const double u = random.get_double();
  double bore_radius = 0, bore_depth = 0;
  if (thinnest - 4 >= 4.5 && u < 0.6) {
    bore = u < 0.35 ? through_bore : blind_bore;
    bore_radius = uniform(random, 4, std::min(8., thinnest - 4));
    if (bore == blind_bore)
      bore_depth = uniform(random, 0.3, 0.6) * top;
  }
  // The area without cuts (bore ends ignored) gives the mean edge once densified; cuts are
  // drawn in it.
  double area = CGAL_PI * (radius.front() * radius.front() + radius.back() * radius.back());
  for (int i = 0; i < sections; ++i) {
    area += 2 * CGAL_PI * radius[i] * length[i];
    if (i + 1 < sections)
      area += CGAL_PI * std::abs(radius[i] * radius[i] - radius[i + 1] * radius[i + 1]);
  }
  area += 2 * CGAL_PI * bore_radius * (bore == through_bore ? top : bore_depth);
  const double edge = mean_edge_for(area, target);

  Feature_tally tally;
  std::vector<Corner> corners;
  auto end_edge = [&](double r, double height) {
    const Corner c = drawn_corner(random, Point_2(r, height), 0.5, 0.15, least_cut * edge,
                                  std::min(widest_cut * edge, (r - bore_radius) / 3));
    tally.count(c, false);
    corners.push_back(c);
  };
  auto bore_edge = [&](double height) {
    const Corner c = drawn_corner(random, Point_2(bore_radius, height), 0.6, 0, edge,
                                  std::min(1.6 * edge, (radius.front() - bore_radius) / 3));
    tally.count(c, false);
    corners.push_back(c);
  };
  corners.push_back({Point_2(0, 0)});
  if (bore == through_bore) {
    corners.clear();
    bore_edge(0);
  }
  end_edge(radius[0], 0);
  for (int i = 0; i < sections; ++i) {
    const double r = radius[i];
    // A groove clear of the section's ends and their cuts.
    const double depth_room = std::min(widest_cut * edge, r - bore_radius - 3);
    const double width = uniform(random, 2.5 * edge, 4 * edge), margin = widest_cut * edge + 1;
    if (length[i] >= width + 2 * margin && depth_room >= least_cut * edge && chance(random, 0.5)) {
      const double depth = uniform(random, least_cut * edge, depth_room);
      const double at = z[i] + uniform(random, margin, length[i] - width - margin);
      Corner bottom_in{Point_2(r - depth, at)}, bottom_out{Point_2(r - depth, at + width)};
      const double widest_rho = std::min(depth, width / 2) - 0.4;
      if (widest_rho > least_cut * edge && chance(random, 0.4)) { // a round-bottomed groove
        const double rho = uniform(random, least_cut * edge, widest_rho);
        bottom_in.kind = bottom_out.kind = Corner::round;
        bottom_in.size = bottom_out.size = rho;
      }
      corners.insert(corners.end(), {Corner{Point_2(r, at)}, bottom_in, bottom_out,
                                     Corner{Point_2(r, at + width)}});
      ++tally.grooves;
    }
    if (i + 1 == sections)
      break;
    // A shoulder from r to the next radius: the larger side's corner is convex, the other
    // concave (a fillet).
    const double next = radius[i + 1], height = std::abs(next - r);
    const Point_2 at_r(r, z[i + 1]), at_next(next, z[i + 1]);
    const bool stepping_in = next < r;
    Corner convex = drawn_corner(random, stepping_in ? at_r : at_next, 0.45, 0.1, least_cut * edge,
                                 std::min(widest_cut * edge, 0.45 * height));
    Corner concave = drawn_corner(random, stepping_in ? at_next : at_r, 0, 0.3, least_cut * edge,
                                  std::min(widest_cut * edge, 0.4 * height));
    tally.count(convex, false);
    tally.count(concave, true);
    if (stepping_in)
      corners.insert(corners.end(), {convex, concave});
    else
      corners.insert(corners.end(), {concave, convex});
  }
  end_edge(radius.back(), top);
  bool closed = false;
  std::string bore_text;
  if (bore == through_bore) {
    bore_edge(top);
    closed = true;
    bore_text = ", through bore";
  } else if (bore == blind_bore) {
    bore_edge(top);
    corners.push_back({Point_2(bore_radius, top - bore_depth)});
    corners.push_back({Point_2(0, top - bore_depth)});
    bore_text = ", blind bore";
  } else {
    corners.push_back({Point_2(0, top)});
  }

  Builder builder(tessellation, chord);
  const double widest = *std::max_element(radius.begin(), radius.end());
  const std::size_t around =
      tessellation == Tessellation::fine ? 360 : builder.divisions(widest, 2 * CGAL_PI);
  builder.revolve(fitted_path(corners, closed), around);
  Generated_part part;
  part.description = "shaft, " + std::to_string(sections) + " sections, " + millimetres(top) +
                     " long" + bore_text + tally.text();
  part.densified_faces = target;
  part.soup = builder.take();
  return part;
}

namespace {

// A through hole: its circle and the height of the face it opens in.
struct Hole {
  Point_2 center;
  double radius = 0, top = 0;
};

// A blind pocket (floor below the top) or a raised boss (top above it), and the holes through
// its floor or top.
struct Level {
  Path loop;
  double height = 0;
  std::vector<std::size_t> holes;
};

// Where features may still go: inside the outline, clear of it and of each other.
class Layout {
public:
  Layout(const std::vector<Point_2> &outline, CGAL::Random &random)
      : outline_(outline), random_(random) {
    for (const Point_2 &p : outline) {
      low_ = Point_2(std::min(low_.x(), p.x()), std::min(low_.y(), p.y()));
      high_ = Point_2(std::max(high_.x(), p.x()), std::max(high_.y(), p.y()));
    }
  }

  bool fits(const Point_2 &c, double r) const {
    if (CGAL::bounded_side_2(outline_.begin(), outline_.end(), c) != CGAL::ON_BOUNDED_SIDE)
      return false;
    for (std::size_t i = 0; i < outline_.size(); ++i) {
      const Point_2 &a = outline_[i], &b = outline_[(i + 1) % outline_.size()];
      const Vector_2 ab = b - a;
      const double t = std::clamp((c - a) * ab / ab.squared_length(), 0., 1.);
      if (std::sqrt(CGAL::squared_distance(c, a + t * ab)) < r + wall_margin)
        return false;
    }
    for (const auto &[o, s] : taken_)
      if (std::sqrt(CGAL::squared_distance(c, o)) < r + s + feature_margin)
        return false;
    return true;
  }

  /// a free place for a disk of radius `r`, taken; none after 300 tries.
  std::optional<Point_2> place(double r) {
    for (int attempt = 0; attempt < 300; ++attempt) {
      const Point_2 c(uniform(random_, low_.x(), high_.x()), uniform(random_, low_.y(), high_.y()));
      if (fits(c, r)) {
        take(c, r);
        return c;
      }
    }
    return std::nullopt;
  }

  void take(const Point_2 &c, double r) { taken_.emplace_back(c, r); }

private:
  static constexpr double wall_margin = 4, feature_margin = 3.5;
  std::vector<Point_2> outline_;
  CGAL::Random &random_;
  Point_2 low_{1e9, 1e9}, high_{-1e9, -1e9};
  std::vector<std::pair<Point_2, double>> taken_;
};

// A rectangle of `width` by `height` centred at `c`, counter-clockwise, its corners rounded by
// `rho` (sharp if 0).
Path rounded_rectangle(const Point_2 &c, double width, double height, double rho) {
  std::vector<Corner> corners;
  for (const auto &[sx, sy] : {std::pair{-1, -1}, {1, -1}, {1, 1}, {-1, 1}})
    corners.push_back({Point_2(c.x() + sx * width / 2, c.y() + sy * height / 2),
                       rho > 0 ? Corner::round : Corner::sharp, rho});
  return cut_corners(corners, true);
}

} // namespace

Generated_part prismatic_part(unsigned index, Tessellation tessellation) {
  CGAL::Random random(part_seed(index, 2));
  const double chord = draw_chord_tolerance(random);
  const std::size_t target = std::size_t(random.get_int(8000, 15001));
  const double thickness = uniform(random, 6, 14);
  const int kind = int(index % 3); // plate, bracket, flange
  Feature_tally tally;
  std::ostringstream description;
  Path outline;
  std::vector<Hole> holes;
  std::vector<Level> pockets, bosses;
  auto convex_corner = [&](const Point_2 &p) {
    const Corner c = drawn_corner(random, p, 0.2, 0.5, 3, 9);
    tally.count(c, false);
    return c;
  };
  auto concave_corner = [&](const Point_2 &p) {
    const Corner c = drawn_corner(random, p, 0, 0.65, 3, 8);
    tally.count(c, true);
    return c;
  };
  if (kind == 0 || kind == 1) {
    std::vector<Corner> corners;
    if (kind == 0) {
      const double w = uniform(random, 70, 120), h = uniform(random, 45, 85);
      for (const auto &[sx, sy] : {std::pair{-1, -1}, {1, -1}, {1, 1}, {-1, 1}})
        corners.push_back(convex_corner(Point_2(sx * w / 2, sy * h / 2)));
      description << "plate " << millimetres(w) << " x " << millimetres(h);
    } else if (chance(random, 0.6)) {
      const double w = uniform(random, 70, 110), h = uniform(random, 60, 100);
      const double a = uniform(random, 22, 35), b = uniform(random, 22, 35);
      corners = {convex_corner(Point_2(0, 0)), convex_corner(Point_2(w, 0)),
                 convex_corner(Point_2(w, b)), concave_corner(Point_2(a, b)),
                 convex_corner(Point_2(a, h)), convex_corner(Point_2(0, h))};
      description << "L bracket " << millimetres(w) << " x " << millimetres(h);
    } else {
      const double w = uniform(random, 80, 120), h = uniform(random, 50, 80);
      const double a = uniform(random, 18, 28), b = uniform(random, 18, 28);
      corners = {convex_corner(Point_2(0, 0)),      convex_corner(Point_2(w, 0)),
                 convex_corner(Point_2(w, h)),      convex_corner(Point_2(w - a, h)),
                 concave_corner(Point_2(w - a, b)), concave_corner(Point_2(a, b)),
                 convex_corner(Point_2(a, h)),      convex_corner(Point_2(0, h))};
      description << "U bracket " << millimetres(w) << " x " << millimetres(h);
    }
    outline = fitted_path(corners, true);
  } else {
    const double r = uniform(random, 35, 55);
    outline = circle(Point_2(0, 0), r);
    description << "flange, diameter " << millimetres(2 * r);
  }
  description << " x " << millimetres(thickness);

  const Builder probe(Tessellation::fine, 0);
  const std::vector<Point_2> outline_points = probe.loop_points(outline);
  // Top, bottom and outline walls (holes ignored) give the mean edge once densified; the
  // features' cuts are drawn in it.
  double perimeter = 0;
  for (std::size_t i = 0; i < outline_points.size(); ++i)
    perimeter += std::sqrt(
        CGAL::squared_distance(outline_points[i], outline_points[(i + 1) % outline_points.size()]));
  const double edge = mean_edge_for(
      2 * CGAL::polygon_area_2(outline_points.begin(), outline_points.end(), msseg_tool::Kernel()) +
          perimeter * thickness,
      target);
  // A depth below the top, at least `least_cut` edges from the top and from the bottom.
  auto depth_below_top = [&](double low, double high) {
    const double least = least_cut * edge, most = thickness - least_cut * edge;
    return std::clamp(uniform(random, low, high) * thickness, least, most);
  };
  const double smallest_hole = std::max(2.5, least_cut * edge);
  // A counterbore's floor is an annulus at least `least_cut` edges wide.
  auto counterbore_radius = [&](double r) { return r + std::max(0.9 * r, least_cut * edge); };
  Layout layout(outline_points, random);
  int counterbores = 0, bolt_holes = 0, hole_count = 0;
  // A hole at `c`, maybe counterbored; with `top` the height of the face it opens in.
  auto add_hole = [&](const Point_2 &c, double r, bool counterbore) {
    holes.push_back({c, r, thickness});
    ++hole_count;
    if (counterbore) {
      const double depth = depth_below_top(0.3, 0.5);
      holes.back().top = thickness - depth;
      pockets.push_back({circle(c, counterbore_radius(r)), thickness - depth, {holes.size() - 1}});
      ++counterbores;
    }
  };
  if (kind == 2) {
    const double r_outer = outline.front().radius;
    const double bore = uniform(random, 6, 12);
    const double widest_hub = std::min(bore + 10, 0.45 * r_outer);
    const double hub =
        widest_hub > bore + 5 && chance(random, 0.7) ? uniform(random, bore + 5, widest_hub) : 0;
    // The bolt circle lies halfway between the hub (or bore) and the rim, its holes (or their
    // counterbores) clear of both by 4 mm and of each other by 3 mm.
    const double inner = std::max(bore, hub) + 4, outer = r_outer - 4;
    const bool counterbored = chance(random, 0.3);
    // The radius a hole takes, with its counterbore.
    auto rim = [&](double r) { return counterbored ? counterbore_radius(r) : r; };
    double hole = uniform(random, smallest_hole, std::max(smallest_hole, 4.5));
    while (hole > 2 && 2 * rim(hole) > outer - inner - 0.1)
      hole *= 0.9;
    const double ring = (inner + outer) / 2;
    int count = std::array<int, 4>{4, 5, 6, 8}[random.get_int(0, 4)];
    while (count > 4 && 2 * ring * std::sin(CGAL_PI / count) < 2 * rim(hole) + 3)
      --count;
    const double turn = uniform(random, 0, 2 * CGAL_PI / count);
    holes.push_back({Point_2(0, 0), bore, thickness});
    ++hole_count;
    if (hub > 0) {
      const double hub_height = uniform(random, 4, 10);
      holes.back().top = thickness + hub_height;
      bosses.push_back({circle(Point_2(0, 0), hub), thickness + hub_height, {0}});
      description << ", hub";
    }
    for (int k = 0; k < count; ++k) {
      const double a = turn + 2 * CGAL_PI * k / count;
      add_hole(Point_2(ring * std::cos(a), ring * std::sin(a)), hole, counterbored);
      ++bolt_holes;
    }
  } else {
    if (kind == 0 && chance(random, 0.35)) {
      const int count = chance(random, 0.5) ? 4 : 6;
      const double hole = uniform(random, smallest_hole, std::max(smallest_hole, 4.)),
                   ring = uniform(random, 10, 16);
      if (const auto c = layout.place(ring + hole)) {
        for (int k = 0; k < count; ++k) {
          const double a = 2 * CGAL_PI * k / count;
          add_hole(Point_2(c->x() + ring * std::cos(a), c->y() + ring * std::sin(a)), hole, false);
          ++bolt_holes;
        }
        if (ring - hole - 3.5 > smallest_hole && chance(random, 0.6))
          add_hole(*c, uniform(random, smallest_hole, ring - hole - 3.5), false);
      }
    }
    const int pocket_count =
        int(chance(random, 0.6)) + int(chance(random, 0.5)) + int(kind == 0 && chance(random, 0.4));
    for (int k = 0; k < pocket_count; ++k) {
      const double depth = depth_below_top(0.35, 0.6);
      Level pocket;
      pocket.height = thickness - depth;
      double inner = 0; // the radius a hole through the floor may take
      double bound = 0;
      double w = 0, h = 0, rho = 0, r = 0;
      const bool round = chance(random, 0.3);
      if (round) {
        r = uniform(random, 6, 12);
        bound = r;
        inner = r - 3;
      } else {
        w = uniform(random, 12, 30);
        h = uniform(random, 10, 24);
        rho = chance(random, 0.3) ? 0 : uniform(random, 2, std::min(5., std::min(w, h) / 2 - 1));
        bound = std::sqrt(w * w + h * h) / 2;
        inner = std::min(w, h) / 2 - 3;
      }
      const auto c = layout.place(bound);
      if (!c)
        continue;
      pocket.loop = round ? circle(*c, r) : rounded_rectangle(*c, w, h, rho);
      if (inner >= smallest_hole + 0.5 && chance(random, 0.3)) {
        holes.push_back({*c, uniform(random, smallest_hole, inner), pocket.height});
        ++hole_count;
        pocket.holes.push_back(holes.size() - 1);
      }
      pockets.push_back(pocket);
    }
    const int free_holes = random.get_int(3, kind == 0 ? 9 : 7);
    for (int k = 0; k < free_holes; ++k) {
      const double r = uniform(random, smallest_hole, std::max(smallest_hole, 6.));
      const bool counterbore = chance(random, 0.25);
      if (const auto c = layout.place(counterbore ? counterbore_radius(r) : r))
        add_hole(*c, r, counterbore);
    }
  }
  description << ", " << hole_count << " holes";
  if (bolt_holes > 0)
    description << " (" << bolt_holes << " on a bolt circle)";
  if (counterbores > 0)
    description << ", " << counterbores << " counterbores";
  const std::size_t plain_pockets = pockets.size() - std::size_t(counterbores);
  if (plain_pockets > 0)
    description << ", " << plain_pockets << " pockets";
  description << tally.text();
  // Faces in a fixed order, the same in every tessellation.
  Builder builder(tessellation, chord);
  auto hole_loop = [&](std::size_t h) {
    return builder.loop_points(circle(holes[h].center, holes[h].radius));
  };
  const std::vector<Point_2> outline_loop = builder.loop_points(outline);
  std::vector<std::vector<Point_2>> bottom{outline_loop}, upper{outline_loop};
  std::vector<bool> in_level(holes.size(), false);
  for (const auto *levels : {&pockets, &bosses})
    for (const Level &level : *levels) {
      upper.push_back(builder.loop_points(level.loop));
      for (std::size_t h : level.holes)
        in_level[h] = true;
    }
  for (std::size_t h = 0; h < holes.size(); ++h) {
    bottom.push_back(hole_loop(h));
    if (!in_level[h])
      upper.push_back(hole_loop(h));
  }
  builder.horizontal_face(builder.new_face(), bottom, 0, false);
  builder.horizontal_face(builder.new_face(), upper, thickness, true);
  for (const Piece &piece : outline)
    builder.wall(builder.new_face(), builder.points_of(piece), 0, thickness, true);
  for (const Hole &hole : holes)
    builder.wall(builder.new_face(), builder.points_of(circle(hole.center, hole.radius).front()), 0,
                 hole.top, false);
  for (const auto *levels : {&pockets, &bosses}) {
    const bool raised = levels == &bosses;
    for (const Level &level : *levels) {
      std::vector<std::vector<Point_2>> loops{builder.loop_points(level.loop)};
      for (std::size_t h : level.holes)
        loops.push_back(hole_loop(h));
      builder.horizontal_face(builder.new_face(), loops, level.height, true);
      for (const Piece &piece : level.loop)
        builder.wall(builder.new_face(), builder.points_of(piece),
                     raised ? thickness : level.height, raised ? level.height : thickness, raised);
    }
  }
  Generated_part part;
  part.description = description.str();
  part.densified_faces = target;
  part.soup = builder.take();
  return part;
}

} // namespace quality
