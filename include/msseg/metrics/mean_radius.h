// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef MSSEG_METRICS_MEAN_RADIUS_H
#define MSSEG_METRICS_MEAN_RADIUS_H

#include <CGAL/Named_function_parameters.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <cmath>
#include <vector>

namespace msseg {

/// \ingroup PkgMSSegMetrics
/// computes the mean radius of a surface as the Princeton Segmentation Benchmark does: the
/// area-weighted mean, over the faces, of the Euclidean distance from the face centroid to the
/// area-weighted centroid of the surface (GAPS' `R3Mesh::AverageRadius`).
///
/// \tparam TriangleMesh a model of `FaceListGraph`, triangles only
/// \tparam NamedParameters a sequence of named parameters
///
/// \param g the mesh
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{the points of the vertices (`CGAL::parameters`)}
///     \cgalParamType{a model of `ReadablePropertyMap` from vertices to `Point_3`}
///     \cgalParamDefault{`boost::get(CGAL::vertex_point, g)`}
///   \cgalParamNEnd
///   \cgalParamNBegin{geom_traits}
///     \cgalParamDescription{the kernel for face areas (`CGAL::parameters`)}
///     \cgalParamType{a model of `Kernel`}
///     \cgalParamDefault{the kernel of the point type}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// \returns the mean radius; 0 for a surface of zero area
template <class TriangleMesh, class NamedParameters = CGAL::parameters::Default_named_parameters>
double mean_radius(const TriangleMesh &g,
                   const NamedParameters &np = CGAL::parameters::default_values()) {
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  const auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                    CGAL::get_const_property_map(CGAL::vertex_point, g));
  struct Sample {
    double area, x, y, z;
  };
  std::vector<Sample> samples;
  samples.reserve(num_faces(g));
  double area = 0, cx = 0, cy = 0, cz = 0;
  for (auto f : faces(g)) {
    Sample s{CGAL::to_double(CGAL::Polygon_mesh_processing::face_area(f, g, np)), 0, 0, 0};
    double n = 0;
    for (auto v : CGAL::vertices_around_face(halfedge(f, g), g)) {
      const auto &p = get(vpm, v);
      s.x += CGAL::to_double(p.x());
      s.y += CGAL::to_double(p.y());
      s.z += CGAL::to_double(p.z());
      ++n;
    }
    s.x /= n;
    s.y /= n;
    s.z /= n;
    area += s.area;
    cx += s.area * s.x;
    cy += s.area * s.y;
    cz += s.area * s.z;
    samples.push_back(s);
  }
  if (!(area > 0))
    return 0;
  cx /= area;
  cy /= area;
  cz /= area;
  double sum = 0;
  for (const Sample &s : samples)
    sum += s.area *
           std::sqrt((s.x - cx) * (s.x - cx) + (s.y - cy) * (s.y - cy) + (s.z - cz) * (s.z - cz));
  return sum / area;
}

} // namespace msseg

#endif
