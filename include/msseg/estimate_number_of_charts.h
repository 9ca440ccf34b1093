// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef MSSEG_ESTIMATE_NUMBER_OF_CHARTS_H
#define MSSEG_ESTIMATE_NUMBER_OF_CHARTS_H

#include <msseg/internal/faces_and_dual_graph.h>
#include <msseg/internal/feature_patches.h>
#include <msseg/internal/merge_weakest_boundaries.h>
#include <msseg/internal/recover_narrow_features.h>
#include <msseg/mean_shift_face_normals.h>
#include <msseg/parameters.h>
#include <msseg/segmentation_statistics.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <numeric>
#include <stdexcept>
#include <string>
#include <vector>

namespace msseg {

/// \ingroup PkgMSSegSegmentation
/// Defaults of the automatic chart count.
struct Chart_count_defaults {
  /// the upper bound `msseg segment --charts auto` uses without `--max-charts`.
  static constexpr std::size_t maximum_number_of_charts = 50;
  /// a patch counts only if its area is at least this share of the mean chart area of the
  /// most charts allowed: stage 2's own limit below which a chart loses its seed
  /// (`Chart_growing_defaults`), at its lowest.
  static constexpr double minimum_patch_share = 0.1;
  /// a patch narrower than h_g counts when at least this share of its boundary edges are
  /// creases of the input (raw normals at least h_n apart).
  static constexpr double crease_boundary_share = 0.95;
};

namespace internal {

/// the largest k such that the k largest patches are each at least `share` times the mean
/// chart area of k charts (an h-index of the patch areas); fills the shares of `estimate`.
inline std::size_t count_significant_patches(std::vector<double> area, double share,
                                             Chart_count_estimate &estimate) {
  const double total = std::accumulate(area.begin(), area.end(), 0.);
  std::sort(area.begin(), area.end(), std::greater<double>());
  std::size_t k = 0;
  for (std::size_t j = 1; j <= area.size(); ++j)
    if (area[j - 1] * double(j) >= share * total)
      k = j;
  estimate.smallest_counted_share = k > 0 && total > 0 ? area[k - 1] / total : 0.;
  estimate.largest_uncounted_share = k < area.size() && total > 0 ? area[k] / total : 0.;
  return std::max<std::size_t>(1, k);
}

/// The depths a patch needs to count.
struct Least_patch_depth {
  double any = 0;            ///< for every patch: stage 1's window fits (h_g)
  double crease_bounded = 0; ///< for a patch whose boundary is a crease of the input
};

/// the number of patches at least `least_area` large and `least.any` deep, or
/// `least.crease_bounded` deep where `crease_bounded[i]`; fills the shares of `estimate`, the
/// largest left out among all patches, and its count of crease-bounded narrow patches.
inline std::size_t count_patches_with_interior(const std::vector<double> &area,
                                               const std::vector<double> &depth,
                                               const std::vector<char> &crease_bounded,
                                               Least_patch_depth least, double least_area,
                                               Chart_count_estimate &estimate) {
  const double total = std::accumulate(area.begin(), area.end(), 0.);
  std::size_t k = 0;
  double smallest = total, largest_left = 0;
  estimate.narrow_crease_patches = 0;
  for (std::size_t i = 0; i < area.size(); ++i) {
    const bool deep = depth[i] >= least.any;
    if (area[i] >= least_area &&
        (deep || (crease_bounded[i] && depth[i] >= least.crease_bounded))) {
      ++k;
      estimate.narrow_crease_patches += !deep;
      smallest = std::min(smallest, area[i]);
    } else {
      largest_left = std::max(largest_left, area[i]);
    }
  }
  estimate.smallest_counted_share = k > 0 && total > 0 ? smallest / total : 0.;
  estimate.largest_uncounted_share = total > 0 ? largest_left / total : 0.;
  return k;
}

/// `msseg::estimate_number_of_charts()` on the faces and dual graph of `g` built beforehand.
/// \pre `maximum` is at least 1
template <class FaceGraph, class FaceNormalMap, class NamedParameters>
Chart_count_estimate
estimate_number_of_charts(const FaceGraph &g, const Faces_and_dual_graph &prepared,
                          FaceNormalMap normals, std::size_t maximum, const NamedParameters &np) {
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  const double share = choose_parameter(get_parameter(np, internal_np::minimum_patch_share),
                                        Chart_count_defaults::minimum_patch_share);
  if (!(share > 0 && share <= 1))
    throw std::invalid_argument("minimum patch share must be in (0, 1], got " +
                                std::to_string(share));
  const Face_data &data = prepared.data;
  const Dual_graph &graph = prepared.graph;
  const double h_n = normal_bandwidth(graph, data, np);

  std::vector<Vector3> normal = face_normal_vectors(g, normals, np);
  // On a clean mesh (a CAD tessellation) stage 2's feature seeding trusts the raw normals
  // where stage 1 contradicts them, and so does the count: on a coarse one, stage 1's window
  // covers most of the part and its pruning leaves a mode or two, while the input's creases are
  // exact. Not its sweeps over neighbours (`recover_narrow_features()`): on a clean smooth
  // surface they cut stage 1's bands into more patches, which stage 2 merges to N_c but the
  // count would keep.
  const bool literal = choose_parameter(get_parameter(np, internal_np::literal), false);
  const bool clean = choose_parameter(get_parameter(np, internal_np::feature_seeding), !literal) &&
                     noise_level(graph, data) == 0;
  if (clean)
    restore_contradicted_raw_normals(data, normal, h_n);
  Chart_count_estimate estimate;
  estimate.maximum = maximum;
  estimate.feature_threshold = h_n;
  estimate.minimum_patch_share = share;
  const double h_g = absolute_geometric_bandwidth(data, np);
  const Feature_patches patches = find_feature_patches(graph, data, normal, h_n, h_g,
                                                       Chart_count_defaults::crease_boundary_share);
  estimate.jumps = patches.jumps;
  estimate.patches = patches.count;
  // On a noisy mesh, a chart needs a face whose stage-1 window, the ball of radius h_g about
  // its centroid, lies in its patch; and stage 2 takes the seed of a chart below `share` of the
  // mean chart area, which is at least that of `maximum` charts. On a mesh too coarse for any
  // window to fit in a patch, the depths say nothing, and the areas alone decide. A narrower patch
  // still counts when its boundary is a crease of the input nearly all along (a gear's tooth land,
  // a bevel between creases): the input itself, not stage 1's window, bounds it. A few edges (its
  // corners, a noisy face) may cross the crease at a slant. Under one mean edge deep it is a row or
  // two of faces, which noise alone makes. On a clean mesh no noise makes patches, and every patch
  // of the area counts, however narrow (a chamfer, a hole's wall of slivers).
  const double total = std::accumulate(patches.area.begin(), patches.area.end(), 0.);
  estimate.counted_patches = count_patches_with_interior(
      patches.area, patches.depth, patches.crease_bounded,
      clean ? Least_patch_depth{} : Least_patch_depth{h_g, data.mean_edge_length},
      share * total / double(maximum), estimate);
  if (estimate.counted_patches == 0)
    estimate.counted_patches = count_significant_patches(patches.area, share, estimate);
  estimate.number_of_charts = std::min(estimate.counted_patches, maximum);
  return estimate;
}

} // namespace internal

/// \ingroup PkgMSSegSegmentation
/// estimates how many charts `g` has from the face normals `normals`, typically the filtered
/// normals of `mean_shift_face_normals()`: the number of its feature-bounded patches.
///
/// Stage 1 gives every face the normal of its mode, so the filtered normal field is nearly
/// piecewise constant, and its jumps are the features. Faces are flood-filled across the edges
/// whose normals differ by less than h_n, stage 1's normal window: two normals closer than
/// that lie in each other's window, and mean shift does not keep them apart; each flood is a
/// patch. Two adjacent patches are then joined where the input bends smoothly and convexly
/// between them: a boundary at least h_g long, the median difference of the raw normals
/// across it below h_n too, and the filtered normals turning convexly. The count is the
/// number of patches with an interior at stage 1's scale: a face at least h_g from the other
/// patches, so that its window (the ball of radius h_g about its centroid) lies in the patch;
/// a narrower patch is a transition between its neighbours (a fillet, a seam between modes),
/// not a region of its own, unless creases of the input bound it nearly all along (at least
/// `Chart_count_defaults::crease_boundary_share` of its boundary edges join raw normals h_n or
/// more apart) and it is at least a mean edge deep: a gear's tooth land, a bevel. A patch must also
/// hold `minimum_patch_share` times the mean chart area of `maximum` charts, below which stage 2
/// takes a chart's seed away whatever the count. On a mesh so coarse that no patch has such a face,
/// the count is instead the largest k such that the k largest patches each hold
/// `minimum_patch_share` times the mean chart area of k charts. On a clean mesh (a CAD
/// tessellation: `Chart_growing_defaults::clean_coplanar_share` of its edges or more join
/// coplanar faces), unless `feature_seeding` is false, the count reads the normals that stage 2's
/// feature seeding seeds from: a face whose filtered normal stage 1 moved 2 h_n or more from its
/// raw normal takes the raw one back (`literal` or `feature_seeding(false)` keep stage 1's), and
/// every patch of the least area counts, however narrow, since no noise makes patches there.
/// The count is at least 1 and at most `maximum`. `doc/manual.md` gives the reasons and the
/// measurements.
///
/// \tparam FaceGraph a model of `FaceListGraph`, triangles only
/// \tparam FaceNormalMap a model of `ReadablePropertyMap` from faces to unit `Vector_3`
/// \tparam NamedParameters a sequence of named parameters
///
/// \param g the mesh
/// \param normals face normals, typically from `mean_shift_face_normals()`
/// \param maximum the upper bound on the count, at least 1
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{minimum_patch_share}
///     \cgalParamDescription{the smallest patch that counts, as a share of the mean chart
///       area of `maximum` charts; smaller gives more and finer charts (`msseg::parameters`)}
///     \cgalParamType{`double`, in (0, 1]}
///     \cgalParamDefault{`0.1`}
///   \cgalParamNEnd
///   \cgalParamNBegin{normal_bandwidth}
///     \cgalParamDescription{stage 1's h_n, which sets the feature threshold
///       (`msseg::parameters`)}
///     \cgalParamType{`double`, positive and finite}
///     \cgalParamDefault{stage 1's default (see `mean_shift_face_normals()`)}
///   \cgalParamNEnd
///   \cgalParamNBegin{geometric_bandwidth}
///     \cgalParamDescription{stage 1's h_g, relative to the longest edge of the bounding box:
///       patch boundaries shorter than it are not joined, and a patch counts only with a face
///       this far from the other patches (`msseg::parameters`)}
///     \cgalParamType{`double`, positive and finite}
///     \cgalParamDefault{3 times the mean edge length}
///   \cgalParamNEnd
///   \cgalParamNBegin{feature_seeding}
///     \cgalParamDescription{whether stage 2 seeds from the feature patches, so that on a clean
///       mesh the count reads the normals it seeds from (`msseg::parameters`)}
///     \cgalParamType{`bool`}
///     \cgalParamDefault{`true` (`false` with `literal`)}
///   \cgalParamNEnd
///   \cgalParamNBegin{literal}
///     \cgalParamDescription{the paper to the letter: stage 1's normals as they are
///       (`msseg::parameters`)}
///     \cgalParamType{`bool`}
///     \cgalParamDefault{`false`}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{the points of the vertices (`CGAL::parameters`)}
///     \cgalParamType{a model of `ReadablePropertyMap` from vertices to `Point_3`}
///     \cgalParamDefault{`boost::get(CGAL::vertex_point, g)`}
///   \cgalParamNEnd
///   \cgalParamNBegin{face_index_map}
///     \cgalParamDescription{a face index in [0, `num_faces(g)`) (`CGAL::parameters`)}
///     \cgalParamType{a model of `ReadablePropertyMap` from faces to `std::size_t`}
///     \cgalParamDefault{an automatically indexed internal map}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_index_map}
///     \cgalParamDescription{a vertex index in [0, `num_vertices(g)`) (`CGAL::parameters`)}
///     \cgalParamType{a model of `ReadablePropertyMap` from vertices to `std::size_t`}
///     \cgalParamDefault{an automatically indexed internal map}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// \pre the normals of `normals` are unit vectors (or null, for a face without one)
/// \returns the count, the patches and the thresholds that chose it
/// \throws std::invalid_argument if `g` is not a non-empty triangle mesh, `maximum` is 0,
///         `minimum_patch_share` is not in (0, 1], or a bandwidth is not positive and finite
template <class FaceGraph, class FaceNormalMap,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
Chart_count_estimate
estimate_number_of_charts(const FaceGraph &g, FaceNormalMap normals, std::size_t maximum,
                          const NamedParameters &np = CGAL::parameters::default_values()) {
  if (maximum == 0)
    throw std::invalid_argument("the maximum number of charts must be at least 1");
  return internal::estimate_number_of_charts(g, internal::collect_faces_and_dual_graph(g, np),
                                             normals, maximum, np);
}

} // namespace msseg

#endif
