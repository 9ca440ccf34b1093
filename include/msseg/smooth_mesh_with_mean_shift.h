// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// Feature-sensitive smoothing (Yamauchi et al. 2005, Figure 3): mean-shift filtering of the
// face normals, then moving the vertices to fit them. See doc/smoothing.md.
#ifndef MSSEG_SMOOTH_MESH_WITH_MEAN_SHIFT_H
#define MSSEG_SMOOTH_MESH_WITH_MEAN_SHIFT_H

#include <msseg/fit_vertices_to_face_normals.h>
#include <msseg/mean_shift_face_normals.h>
#include <msseg/parameters.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/boost/graph/properties.h>

#include <cstddef>

namespace msseg {

/// Defaults of the smoothing stage, in one place so the documentation and the tool can quote
/// them.
struct Smoothing_defaults {
  static constexpr unsigned int number_of_fitting_iterations = 20;
};

/// \ingroup PkgMSSegSmoothing
/// smooths `g` while keeping, and sharpening, its creases: the face normals are filtered by
/// `msseg::mean_shift_face_normals()`, then the vertices are moved to fit them by
/// `msseg::fit_vertices_to_face_normals()` (Yamauchi et al. 2005, section 2 and Figure 3, after
/// their reference [21], Ohtake, Belyaev and Seidel 2002).
///
/// This is one round: filter once, fit once, as in the paper. Running it again re-filters the
/// normals of the smoothed mesh and smooths further; mean shift already returns cluster modes,
/// so a second round changes much less than the first (see doc/smoothing.md for numbers).
///
/// `h_n` (`normal_bandwidth`) sets which normals are averaged together, so a larger `h_n`
/// smooths more and keeps only creases sharper than about `2 asin(h_n / 2)`; `h_g`
/// (`geometric_bandwidth`) sets the size of the neighbourhood, so a larger `h_g` removes
/// larger features.
///
/// \tparam FaceGraph a model of `MutableFaceGraph` (e.g. `CGAL::Surface_mesh`,
///         `CGAL::Polyhedron_3`)
/// \tparam NamedParameters a sequence of \ref bgl_namedparameters "Named Parameters"
///
/// \param g the triangle mesh to smooth, in place
/// \param np an optional sequence of named parameters: all those of
///        `msseg::mean_shift_face_normals()` (`geometric_bandwidth`, `normal_bandwidth`,
///        `number_of_iterations`, ...) are passed to it unchanged, and
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{msseg::parameters::number_of_fitting_iterations}
///     \cgalParamDescription{the number of vertex updates of
///       `msseg::fit_vertices_to_face_normals()`. `CGAL::parameters::number_of_iterations`
///       is not used for this: it caps the mean-shift iterations}
///     \cgalParamType{unsigned int}
///     \cgalParamDefault{`20`}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_is_constrained_map}
///     \cgalParamDescription{vertices that must not move (passed to the fitting)}
///     \cgalParamType{a model of `ReadablePropertyMap` from vertices to `bool`}
///     \cgalParamDefault{no vertex is constrained}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{a property map associating points to the vertices of `g`}
///     \cgalParamType{a model of `ReadWritePropertyMap` from vertices to `%Point_3`}
///     \cgalParamDefault{`boost::get(CGAL::vertex_point, g)`}
///   \cgalParamNEnd
///   \cgalParamNBegin{geom_traits}
///     \cgalParamDescription{an instance of a geometric traits class}
///     \cgalParamType{a class model of `Kernel`}
///     \cgalParamDefault{a \cgal kernel deduced from the point type, using `CGAL::Kernel_traits`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// \pre `g` is a triangle mesh with at least one face and finite coordinates; otherwise
///      `std::invalid_argument` is thrown.
/// \returns the number of distinct normal modes found by the mean shift
template <class FaceGraph, class NamedParameters = CGAL::parameters::Default_named_parameters>
std::size_t
smooth_mesh_with_mean_shift(FaceGraph &g,
                            const NamedParameters &np = CGAL::parameters::default_values()) {
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  typedef typename CGAL::GetGeomTraits<FaceGraph, NamedParameters>::type Geom_traits;
  typedef typename Geom_traits::Vector_3 Vector_3;

  internal::check_triangle_mesh(g, "msseg::smooth_mesh_with_mean_shift");
  const unsigned int fitting_iterations =
      choose_parameter(get_parameter(np, internal_np::number_of_fitting_iterations),
                       Smoothing_defaults::number_of_fitting_iterations);

  auto filtered_normals = get(CGAL::dynamic_face_property_t<Vector_3>(), g);
  const std::size_t modes = mean_shift_face_normals(g, filtered_normals, np);
  // The outer number_of_iterations shadows the mean-shift one passed in np.
  fit_vertices_to_face_normals(g, filtered_normals, np.number_of_iterations(fitting_iterations));
  return modes;
}

} // namespace msseg

#endif // MSSEG_SMOOTH_MESH_WITH_MEAN_SHIFT_H
