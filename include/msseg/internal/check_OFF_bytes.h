// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// Structural check of ASCII OFF bytes, run before CGAL 5.5's `read_OFF()` sees them. That
// reader trusts the file: a huge count reaches `resize()` (allocations of many GiB), a face
// size such as `-1` or `1e300` is cast from double to size_t (undefined behaviour), and
// colour or texture entries are read past the numbers of a line. The check rejects all of
// that with one-line messages, so that what reaches CGAL is safe to parse.
#ifndef MSSEG_INTERNAL_CHECK_OFF_BYTES_H
#define MSSEG_INTERNAL_CHECK_OFF_BYTES_H

#include <msseg/internal/text_cursor.h>

#include <array>
#include <cctype>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

namespace msseg {
namespace internal {

/// reads the header keyword at `in` (after comments), refusing homogeneous, n-dimensional
/// and binary OFF; returns the keyword, sets `keyword_begin` to its offset and leaves `in` at
/// the first count.
inline std::string read_OFF_keyword(Text_cursor &in, std::size_t &keyword_begin) {
  in.skip_comments();
  if (in.at_end())
    fail_file("OFF", "no 'OFF' header");
  keyword_begin = in.pos;
  in.advance();
  while (!in.at_end() && std::isalnum(static_cast<unsigned char>(in.text[in.pos])))
    in.advance();
  const std::string keyword = in.text.substr(keyword_begin, in.pos - keyword_begin);
  std::size_t k = 0;
  if (keyword.compare(k, 2, "ST") == 0)
    k += 2;
  if (k < keyword.size() && keyword[k] == 'C')
    ++k;
  if (k < keyword.size() && keyword[k] == 'N')
    ++k;
  if (k < keyword.size() && (keyword[k] == '4' || keyword[k] == 'n'))
    fail_file("OFF", "'" + keyword + "' (homogeneous or n-dimensional OFF) is not supported");
  if (keyword.substr(k) != "OFF")
    fail_file("OFF", "no 'OFF' header (first word is '" + keyword.substr(0, 20) + "')");
  if (!in.at_end())
    in.advance(); // CGAL consumes the character after the keyword
  in.skip_comments();
  if (!in.at_end() && !std::isdigit(static_cast<unsigned char>(in.text[in.pos])))
    fail_file("OFF", "binary OFF and headers without counts are not supported");
  return keyword;
}

/// reads the three header counts at `in` and returns the vertex and face counts, once they
/// are known to fit in the bytes that remain.
inline std::array<std::size_t, 2> read_OFF_counts(Text_cursor &in) {
  std::size_t counts[3] = {0, 0, 0};
  for (std::size_t &count : counts)
    if (!parse_count(in.next_word(), count) || count > 2147483647u)
      fail_file(
          "OFF",
          "the header needs three counts (vertices, faces, edges) as non-negative integers, " +
              in.where());
  const std::size_t nv = counts[0], nf = counts[1];
  // A vertex line takes at least 6 bytes ("0 0 0\n"), a face line 2 ("0\n"). This bounds
  // what CGAL allocates from the header (it resizes to these counts before reading).
  const std::size_t remaining = in.text.size() - in.pos;
  if (6 * nv + 2 * nf > remaining + 1)
    fail_file("OFF", "the header announces " + std::to_string(nv) + " vertices and " +
                         std::to_string(nf) + " faces, more than the remaining " +
                         std::to_string(remaining) + " bytes can hold (truncated file?)");
  return {{nv, nf}};
}

/// the words of the next line of data at `in` that is not a comment, without its trailing
/// comment, and in `where` its line; `k` of `n` `items` were read before (for the message of
/// a truncated file).
inline std::vector<std::string> next_OFF_line(Text_cursor &in, std::size_t k, std::size_t n,
                                              const std::string &items, std::string &where) {
  in.skip_comments();
  if (in.at_end())
    fail_file("OFF", "the file ends after " + std::to_string(k) + " of " + std::to_string(n) + " " +
                         items + " (truncated file?)");
  where = in.where();
  std::string line = in.get_line();
  return split_words(line.substr(0, line.find('#')));
}

/// checks the `nv` vertex lines at `in`: three finite numbers each.
inline void check_OFF_vertex_lines(Text_cursor &in, std::size_t nv) {
  for (std::size_t v = 0; v < nv; ++v) {
    std::string where;
    const std::vector<std::string> words = next_OFF_line(in, v, nv, "vertices", where);
    const std::string label = "vertex " + std::to_string(v) + " (" + where + ")";
    for (std::size_t c = 0; c < 3; ++c) {
      double value = 0;
      if (c >= words.size())
        fail_file("OFF", label + " has fewer than 3 coordinates");
      switch (classify_number(words[c], value)) {
      case Number_kind::nan:
        fail_file("OFF", label + " has a NaN coordinate");
      case Number_kind::infinite:
        fail_file("OFF", label + " has an infinite coordinate ('" + words[c].substr(0, 30) + "')");
      case Number_kind::not_a_number:
        fail_file("OFF", label + ": '" + words[c].substr(0, 30) + "' is not a number");
      case Number_kind::number:
        break;
      }
    }
  }
}

/// checks the `nf` face lines at `in`: a size, then that many indices below `nv`.
inline void check_OFF_face_lines(Text_cursor &in, std::size_t nf, std::size_t nv) {
  for (std::size_t f = 0; f < nf; ++f) {
    std::string where;
    const std::vector<std::string> words = next_OFF_line(in, f, nf, "faces", where);
    const std::string label = "face " + std::to_string(f) + " (" + where + ")";
    // CGAL reads every entry as a double and casts; only exact non-negative integers are safe.
    auto integer = [&](std::size_t w, double &value) {
      return w < words.size() && classify_number(words[w], value) == Number_kind::number &&
             value >= 0 && value < 4294967296.0 && std::floor(value) == value;
    };
    double size = 0;
    if (!integer(0, size))
      fail_file("OFF", label + " does not start with a vertex count");
    for (std::size_t j = 1; j <= static_cast<std::size_t>(size); ++j) {
      double index = 0;
      if (j >= words.size())
        fail_file("OFF", label + " announces " + std::to_string(static_cast<std::size_t>(size)) +
                             " vertices but lists " + std::to_string(words.size() - 1));
      if (!integer(j, index))
        fail_file("OFF", label + ": vertex index '" + words[j].substr(0, 30) +
                             "' is not a non-negative integer");
      if (index >= static_cast<double>(nv))
        fail_file("OFF", label + " has vertex index " +
                             std::to_string(static_cast<std::size_t>(index)) + ", out of range (" +
                             std::to_string(nv) + " vertices)");
    }
  }
}

/// checks ASCII OFF `text` the way CGAL's `File_scanner_OFF` will read it (header, then one
/// line per vertex, then one line per face) and returns `text` with the header keyword
/// reduced to `OFF`, which makes CGAL ignore colours, normals and texture coordinates
/// (its readers of those index past the numbers of a line).
/// \throws msseg::Input_error naming the problem and the line.
inline std::string checked_OFF_text(const std::string &text) {
  Text_cursor in(text);
  std::size_t keyword_begin = 0;
  const std::string keyword = read_OFF_keyword(in, keyword_begin);
  const std::array<std::size_t, 2> counts = read_OFF_counts(in);
  check_OFF_vertex_lines(in, counts[0]);
  check_OFF_face_lines(in, counts[1], counts[0]);
  std::string plain = text;
  plain.replace(keyword_begin, keyword.size(), "OFF");
  return plain;
}

} // namespace internal
} // namespace msseg

#endif // MSSEG_INTERNAL_CHECK_OFF_BYTES_H
