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

/// \ingroup PkgMSSegSmoothing
/// Defaults of the smoothing stage, in one place so the documentation and the tool can quote
/// them.
struct Smoothing_defaults {
  static constexpr unsigned int number_of_fitting_iterations = 20; ///< vertex updates a round
  /// rounds (filter, then fit) at most, while the adaptive h_n stays above its floor.
  static constexpr unsigned int maximum_rounds = 3;
};

/// \ingroup PkgMSSegSmoothing
/// smooths `g` while keeping, and sharpening, its creases: the face normals are filtered by
/// `msseg::mean_shift_face_normals()`, then the vertices are moved to fit them by
/// `msseg::fit_vertices_to_face_normals()` (Yamauchi et al. 2005, section 2 and Figure 3, after
/// their reference [21], Ohtake, Belyaev and Seidel 2002).
///
/// This is one round, as in the paper, unless the normals are so noisy that the adaptive
/// normal bandwidth h_n is widened past its floor (0.3): the round then repeats, up to three
/// times, until h_n is back at the floor. Why, and how the bandwidths act on the result:
/// `doc/smoothing.md`, "Parameters and defaults" and "Rounds".
///
/// \tparam ConcurrencyTag `CGAL::Sequential_tag`, `CGAL::Parallel_tag` (needs TBB) or
///         `CGAL::Parallel_if_available_tag`, the default; the mean shift's, and the result is
///         the same with each
/// \tparam FaceGraph a model of `MutableFaceGraph` (e.g. `CGAL::Surface_mesh`,
///         `CGAL::Polyhedron_3`)
/// \tparam NamedParameters a sequence of named parameters
///
/// \param g the triangle mesh to smooth, in place
/// \param np an optional sequence of named parameters among the ones listed below; those of
///        the mean shift are passed to `msseg::mean_shift_face_normals()` unchanged, and are
///        described in full there
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{number_of_fitting_iterations}
///     \cgalParamDescription{the number of vertex updates of
///       `msseg::fit_vertices_to_face_normals()`. `CGAL::parameters::number_of_iterations`
///       is not used for this: it caps the mean-shift iterations (`msseg::parameters`)}
///     \cgalParamType{`unsigned int`}
///     \cgalParamDefault{`20`}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_is_constrained_map}
///     \cgalParamDescription{vertices that must not move, passed to the fitting
///       (`CGAL::parameters`)}
///     \cgalParamType{a model of `ReadablePropertyMap` from vertices to `bool`}
///     \cgalParamDefault{no vertex is constrained}
///   \cgalParamNEnd
///   \cgalParamNBegin{geometric_bandwidth}
///     \cgalParamDescription{the mean shift's h_g, relative to the longest edge of the bounding
///       box; a larger h_g removes larger features (`msseg::parameters`)}
///     \cgalParamType{`double`, positive and finite}
///     \cgalParamDefault{3 times the mean edge length}
///   \cgalParamNEnd
///   \cgalParamNBegin{normal_bandwidth}
///     \cgalParamDescription{the mean shift's h_n; a larger h_n smooths more and keeps only
///       sharper creases (`msseg::parameters`)}
///     \cgalParamType{`double`, positive and finite}
///     \cgalParamDefault{adaptive, from `0.3` to `0.8` (see `msseg::mean_shift_face_normals()`)}
///   \cgalParamNEnd
///   \cgalParamNBegin{number_of_iterations}
///     \cgalParamDescription{the mean shift's iteration cap per face (`CGAL::parameters`)}
///     \cgalParamType{`unsigned int`}
///     \cgalParamDefault{`50`}
///   \cgalParamNEnd
///   \cgalParamNBegin{convergence_tolerance}
///     \cgalParamDescription{the mean shift's stopping step, a fraction of both bandwidths
///       (`msseg::parameters`)}
///     \cgalParamType{`double`, non-negative}
///     \cgalParamDefault{`1e-3`}
///   \cgalParamNEnd
///   \cgalParamNBegin{mode_merge_tolerance}
///     \cgalParamDescription{the mean shift's chaining distance between modes, a fraction of
///       both bandwidths (`msseg::parameters`)}
///     \cgalParamType{`double`, non-negative}
///     \cgalParamDefault{`0.5`}
///   \cgalParamNEnd
///   \cgalParamNBegin{minimum_region_area}
///     \cgalParamDescription{regions of one mode below this area (model units) take the mode
///       of their surroundings; ignored if `literal` (`msseg::parameters`)}
///     \cgalParamType{`double`}
///     \cgalParamDefault{the area of a disc of radius h_g / 3}
///   \cgalParamNEnd
///   \cgalParamNBegin{literal}
///     \cgalParamDescription{the mean shift of the paper to the letter (`msseg::parameters`)}
///     \cgalParamType{`bool`}
///     \cgalParamDefault{`false`}
///   \cgalParamNEnd
///   \cgalParamNBegin{statistics}
///     \cgalParamDescription{filled with what the mean shift did (`msseg::parameters`)}
///     \cgalParamType{`msseg::Segmentation_statistics*`}
///     \cgalParamDefault{`nullptr`}
///   \cgalParamNEnd
///   \cgalParamNBegin{face_normal_map}
///     \cgalParamDescription{input normals for the mean shift, when the caller has them
///       (`CGAL::parameters`)}
///     \cgalParamType{a model of `ReadablePropertyMap` from faces to `Vector_3`}
///     \cgalParamDefault{computed from the vertex positions}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{a property map associating points to the vertices of `g`
///       (`CGAL::parameters`)}
///     \cgalParamType{a model of `ReadWritePropertyMap` from vertices to `%Point_3`}
///     \cgalParamDefault{`boost::get(CGAL::vertex_point, g)`}
///   \cgalParamNEnd
///   \cgalParamNBegin{geom_traits}
///     \cgalParamDescription{an instance of a geometric traits class (`CGAL::parameters`)}
///     \cgalParamType{a class model of `Kernel`}
///     \cgalParamDefault{a \cgal kernel deduced from the point type, using `CGAL::Kernel_traits`}
///   \cgalParamNEnd
///   \cgalParamNBegin{face_index_map}
///     \cgalParamDescription{a face index in [0, `num_faces(g)`), for the mean shift
///       (`CGAL::parameters`)}
///     \cgalParamType{a model of `ReadablePropertyMap` from faces to `std::size_t`}
///     \cgalParamDefault{an automatically indexed internal map}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_index_map}
///     \cgalParamDescription{a vertex index in [0, `num_vertices(g)`), for the mean shift
///       (`CGAL::parameters`)}
///     \cgalParamType{a model of `ReadablePropertyMap` from vertices to `std::size_t`}
///     \cgalParamDefault{an automatically indexed internal map}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// \returns the number of distinct normal modes found by the mean shift
/// \throws std::invalid_argument if `g` is not a non-empty triangle mesh, or in any other case
///         where `msseg::mean_shift_face_normals()` throws it (non-finite coordinates, a
///         bandwidth that is not positive and finite, ...)
template <class ConcurrencyTag = CGAL::Parallel_if_available_tag, class FaceGraph,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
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
  // An h_n widened past its floor means normals noisier than the feature angle. One round
  // lowers the noise, so the next round's h_n is narrower and resolves the creases better.
  // Given normals (face_normal_map) or a given h_n leave nothing to adapt: one round.
  constexpr bool adaptive =
      CGAL::parameters::is_default_parameter<NamedParameters,
                                             internal_np::normal_bandwidth_t>::value &&
      CGAL::parameters::is_default_parameter<NamedParameters,
                                             CGAL::internal_np::face_normal_t>::value;
  Segmentation_statistics round_stats;
  std::size_t modes = 0;
  double seconds = 0;
  for (unsigned int round = 1;; ++round) {
    modes = mean_shift_face_normals<ConcurrencyTag>(g, filtered_normals,
                                                    parameters::statistics(&round_stats, np));
    seconds += round_stats.mean_shift_seconds;
    // The outer number_of_iterations shadows the mean-shift one passed in np.
    fit_vertices_to_face_normals(g, filtered_normals, np.number_of_iterations(fitting_iterations));
    if (!adaptive || round >= Smoothing_defaults::maximum_rounds ||
        !(round_stats.normal_bandwidth > Mean_shift_defaults::normal_bandwidth))
      break;
  }
  Segmentation_statistics *stats = choose_parameter(
      get_parameter(np, internal_np::statistics), static_cast<Segmentation_statistics *>(nullptr));
  if (stats) { // the last round's figures, and the time of all
    *stats = round_stats;
    stats->mean_shift_seconds = seconds;
  }
  return modes;
}

} // namespace msseg

#endif // MSSEG_SMOOTH_MESH_WITH_MEAN_SHIFT_H
