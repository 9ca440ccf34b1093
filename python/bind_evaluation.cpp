// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// read_mesh and evaluate: the loading and repair of `msseg::io` and the metrics of
// `msseg/metrics`, scored as `msseg evaluate` scores them, so that results and messages are the
// tool's (the tests compare them).
#include "bindings.h"
#include "mesh_from_arrays.h"

#include <msseg/io/add_removed_input_faces.h>
#include <msseg/metrics/segmentation_metrics.h>

#include <boost/property_map/property_map.hpp>

#include <pybind11/stl.h>

#include <optional>
#include <unordered_set>

namespace msseg_python {

namespace {

using namespace pybind11::literals;

/// The faces the metrics count, so that every row of F is scored with its own label, as
/// `msseg evaluate` scores a file's faces: the repaired mesh's faces, then one for each row
/// the repair removed; `face_row[f]` is the row face f scores.
struct Scoring_mesh {
  Mesh mesh;
  std::vector<std::size_t> face_row;
};

Scoring_mesh scoring_mesh(const Loaded_mesh &loaded) {
  Scoring_mesh s{loaded.mesh, {}};
  s.face_row = msseg::io::add_removed_input_faces(s.mesh, loaded.report);
  return s;
}

std::size_t count_segments(const std::vector<std::size_t> &labels) {
  return std::unordered_set<std::size_t>(labels.begin(), labels.end()).size();
}

py::tuple read_mesh(const std::string &path) {
  // A C string would end at the NUL, and so would the message naming the file: show it as \0.
  if (path.find('\0') != std::string::npos) {
    std::string shown;
    for (char c : path)
      shown += c == '\0' ? std::string("\\0") : std::string(1, c);
    throw std::invalid_argument("path '" + shown +
                                "' contains a NUL character, which no file name can hold");
  }
  Loaded_mesh loaded;
  {
    py::gil_scoped_release release;
    loaded = mesh_from_file(path);
  }
  return py::make_tuple(vertex_array(loaded.mesh), face_array(loaded.mesh), report_dict(loaded));
}

/// the metrics under the keys of `msseg evaluate --json`; an undefined Cut Discrepancy is None.
py::dict metrics_dict(const msseg::Segmentation_metrics &m) {
  const std::optional<double> &cd = m.cut_discrepancy;
  return py::dict("cut_discrepancy"_a = cd ? py::object(py::float_(*cd)) : py::object(py::none()),
                  "hamming_distance"_a = m.hamming.distance, "hamming_rm"_a = m.hamming.rm,
                  "hamming_rf"_a = m.hamming.rf, "one_minus_rand_index"_a = 1 - m.rand_index,
                  "global_consistency_error"_a = m.consistency.gce,
                  "local_consistency_error"_a = m.consistency.lce);
}

/// a 1-D array is one reference; a 2-D array or a sequence holds one per row or item.
std::vector<py::object> reference_items(const py::object &references) {
  std::vector<py::object> items;
  if (py::isinstance<py::array>(references) && py::array(references).ndim() == 1)
    items.push_back(references);
  else if (py::isinstance<py::array>(references) || py::isinstance<py::sequence>(references))
    for (const py::handle &item : references)
      items.push_back(py::reinterpret_borrow<py::object>(item));
  else
    throw std::invalid_argument("references must be an array of labels or a sequence of them");
  if (items.empty())
    throw std::invalid_argument("references is empty: give at least one reference segmentation");
  return items;
}

py::dict evaluate(const py::object &V, const py::object &F, const py::object &labels,
                  const py::object &references) {
  Soup soup = soup_from_arrays(V, F);
  const std::size_t faces = soup.polygons.size();
  const std::vector<std::size_t> file_labels = labels_from_array(labels, faces, "labels");
  std::vector<std::vector<std::size_t>> file_references;
  const std::vector<py::object> items = reference_items(references);
  for (std::size_t r = 0; r < items.size(); ++r)
    file_references.push_back(
        labels_from_array(items[r], faces, "references[" + std::to_string(r) + "]"));

  std::vector<msseg::Segmentation_metrics> per_reference;
  msseg::Segmentation_metrics mean;
  std::size_t segments = 0;
  std::vector<std::size_t> reference_segments;
  {
    py::gil_scoped_release release;
    const Loaded_mesh loaded = mesh_from_soup(std::move(soup));
    // Rows that the repair removed (duplicate, degenerate) are scored as faces of their own.
    const Scoring_mesh scoring = scoring_mesh(loaded);
    const auto index = get(CGAL::face_index, scoring.mesh);
    const std::vector<std::size_t> mesh_labels =
        msseg::io::labels_of_input_faces(scoring.face_row, file_labels);
    for (const std::vector<std::size_t> &r : file_references) {
      const std::vector<std::size_t> mesh_reference =
          msseg::io::labels_of_input_faces(scoring.face_row, r);
      per_reference.push_back(msseg::segmentation_metrics(
          scoring.mesh, boost::make_iterator_property_map(mesh_labels.begin(), index),
          boost::make_iterator_property_map(mesh_reference.begin(), index)));
      reference_segments.push_back(count_segments(r));
    }
    mean = msseg::mean_over_references(per_reference);
    segments = count_segments(file_labels);
  }
  py::list per;
  for (std::size_t r = 0; r < per_reference.size(); ++r)
    per.append(py::dict("segments"_a = reference_segments[r],
                        "metrics"_a = metrics_dict(per_reference[r])));
  return py::dict("faces"_a = faces, "segments"_a = segments, "mean"_a = metrics_dict(mean),
                  "references"_a = per);
}

} // namespace

void bind_evaluation(py::module_ &m) {
  m.def("read_mesh", &read_mesh, py::arg("path"),
        "read_mesh(path) -> (V, F, report)\n\n"
        "Loads an OFF, OBJ, PLY or STL file with the repair `msseg segment` applies: V is\n"
        "n x 3 float64, F is m x 3 int64, report the repairs as a dict (report['actions'],\n"
        "one line each; report['input_face_to_face'][k], the row of F that carries the k-th\n"
        "face of the file).");
  m.def("evaluate", &evaluate, py::arg("V"), py::arg("F"), py::arg("labels"), py::arg("references"),
        "evaluate(V, F, labels, references) -> dict\n\n"
        "The Princeton Segmentation Benchmark's metrics of labels (one per row of F) against\n"
        "one reference (an array) or several (a sequence or a 2-D array), as\n"
        "`msseg evaluate --json`: d['mean'] and d['references'][r]['metrics'], each with\n"
        "cut_discrepancy (None where undefined), hamming_distance, hamming_rm, hamming_rf,\n"
        "one_minus_rand_index, global_consistency_error and local_consistency_error.");
}

} // namespace msseg_python
