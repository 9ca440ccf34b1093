// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// The Princeton Segmentation Benchmark's `.seg` format: plain text, one non-negative integer
// label per line, one line per face, in the face order of the mesh file.
#ifndef MSSEG_IO_READ_FACE_LABELS_H
#define MSSEG_IO_READ_FACE_LABELS_H

#include <msseg/io/input_error.h>

#include <boost/graph/graph_traits.hpp>
#include <boost/property_map/property_map.hpp>

#include <charconv>
#include <cstddef>
#include <fstream>
#include <istream>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

namespace msseg::io {
namespace internal {

inline std::string seg_line_error(const std::string &name, std::size_t line,
                                  const std::string &what) {
  return "'" + name + "' line " + std::to_string(line) + ": " + what;
}

inline std::string quoted_excerpt(const std::string &text) {
  return "'" + (text.size() > 24 ? text.substr(0, 24) + "..." : text) + "'";
}

} // namespace internal

/// reads face labels in the PSB `.seg` format from `in`.
///
/// Leading and trailing blanks on a line, Windows line ends and blank lines at the very end
/// are accepted; anything else that is not one non-negative integer per line is an error.
///
/// \param in the stream to read
/// \param number_of_faces the number of faces of the mesh, which must equal the number of labels
/// \param name the file name quoted in error messages
/// \returns the labels, the k-th for the k-th face of the mesh file
/// \throws msseg::io::Input_error with a one-line message naming `name` and the line, for a
///         malformed line, a negative label, a label count other than `number_of_faces`, or
///         a read error
inline std::vector<std::size_t> read_face_labels(std::istream &in, std::size_t number_of_faces,
                                                 const std::string &name) {
  std::vector<std::size_t> labels;
  labels.reserve(number_of_faces);
  std::string line;
  std::size_t line_number = 0, first_blank = 0;
  while (std::getline(in, line)) {
    ++line_number;
    const std::size_t begin = line.find_first_not_of(" \t\r");
    if (begin == std::string::npos) {
      if (first_blank == 0)
        first_blank = line_number;
      continue;
    }
    if (first_blank != 0) // blank lines are only allowed at the end of the file
      throw Input_error(
          internal::seg_line_error(name, first_blank, "empty line, expected a label"));
    const std::string text = line.substr(begin, line.find_last_not_of(" \t\r") + 1 - begin);
    if (labels.size() == number_of_faces)
      throw Input_error(internal::seg_line_error(name, line_number,
                                                 "more labels than the mesh's " +
                                                     std::to_string(number_of_faces) + " faces"));
    std::size_t value = 0;
    const char *first = text.data();
    const char *last = text.data() + text.size();
    const bool negative = text[0] == '-';
    const auto [end, ec] = std::from_chars(first + (negative ? 1 : 0), last, value);
    if (ec == std::errc::result_out_of_range && end == last)
      throw Input_error(internal::seg_line_error(
          name, line_number, "label " + internal::quoted_excerpt(text) + " is too large"));
    if (ec != std::errc() || end != last || end == first + (negative ? 1 : 0))
      throw Input_error(internal::seg_line_error(name, line_number,
                                                 "expected one integer label, found " +
                                                     internal::quoted_excerpt(text)));
    if (negative && value != 0)
      throw Input_error(internal::seg_line_error(name, line_number, "negative label " + text));
    labels.push_back(value);
  }
  if (in.bad())
    throw Input_error("cannot read '" + name + "': read error after line " +
                      std::to_string(line_number));
  if (labels.size() != number_of_faces)
    throw Input_error(internal::seg_line_error(
        name, labels.size() + 1,
        "the file ends after " + std::to_string(labels.size()) + " labels, but the mesh has " +
            std::to_string(number_of_faces) + " faces (one label per line, one line per face)"));
  return labels;
}

/// reads face labels in the PSB `.seg` format from the file `filename`; see the stream overload.
///
/// \param filename the file to read, also quoted in error messages
/// \param number_of_faces the number of faces of the mesh, which must equal the number of labels
/// \returns the labels, the k-th for the k-th face of the mesh file
/// \throws msseg::io::Input_error as the stream overload, and when the file cannot be opened
inline std::vector<std::size_t> read_face_labels(const std::string &filename,
                                                 std::size_t number_of_faces) {
  std::ifstream in(filename);
  if (!in)
    throw Input_error("cannot read '" + filename + "': no such file or not readable");
  return read_face_labels(in, number_of_faces, filename);
}

/// reads face labels in the PSB `.seg` format from `filename` into `labels`: the k-th line
/// goes to the k-th face of `faces(g)`, which for a mesh read from a file is the file's order.
///
/// \tparam FaceListGraph a model of `FaceListGraph`
/// \tparam FaceLabelMap a model of `WritablePropertyMap` from faces to an integer type
///
/// \param filename the file to read
/// \param g the mesh, whose face count the file must match
/// \param[out] labels receives the label of every face
/// \throws msseg::io::Input_error as the file overload
template <class FaceListGraph, class FaceLabelMap>
void read_face_labels(const std::string &filename, const FaceListGraph &g, FaceLabelMap labels) {
  using Label = typename boost::property_traits<FaceLabelMap>::value_type;
  const std::vector<std::size_t> values = read_face_labels(filename, num_faces(g));
  std::size_t k = 0;
  for (auto f : faces(g))
    put(labels, f, static_cast<Label>(values[k++]));
}

/// writes face labels in the PSB `.seg` format, one per line; the caller checks `out`.
inline void write_face_labels(std::ostream &out, const std::vector<std::size_t> &labels) {
  for (std::size_t label : labels)
    out << label << '\n';
}

/// writes face labels in the PSB `.seg` format to the file `filename`.
///
/// \throws std::runtime_error when the file cannot be written
inline void write_face_labels(const std::string &filename, const std::vector<std::size_t> &labels) {
  std::ofstream out(filename);
  write_face_labels(out, labels);
  out.close();
  if (!out)
    throw std::runtime_error("cannot write '" + filename + "'");
}

/// writes the labels of the faces of `g`, in the order of `faces(g)`, to the file `filename`.
///
/// \tparam FaceListGraph a model of `FaceListGraph`
/// \tparam FaceLabelMap a model of `ReadablePropertyMap` from faces to a non-negative integer type
///
/// \param filename the file to write
/// \param g the mesh
/// \param labels the label of every face
/// \throws std::runtime_error when the file cannot be written
template <class FaceListGraph, class FaceLabelMap>
void write_face_labels(const std::string &filename, const FaceListGraph &g, FaceLabelMap labels) {
  std::vector<std::size_t> values;
  values.reserve(num_faces(g));
  for (auto f : faces(g))
    values.push_back(static_cast<std::size_t>(get(labels, f)));
  write_face_labels(filename, values);
}

} // namespace msseg::io

#endif // MSSEG_IO_READ_FACE_LABELS_H
