// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// Reading OBJ text from memory, for the files CGAL 5.5's `read_OBJ()` reads plainly: `v` lines
// of three decimal numbers, `f` lines of indices (with optional `/vt/vn` parts) separated by
// spaces, comments, `vt`, `vn` and grouping lines. It gives the soup that reader gives, faster
// (doc/performance.md, "Reading"; numbers with `std::from_chars`, correctly rounded like the
// `strtod` behind `operator>>`). Any other line, or a file that reader would refuse, makes it give
// up, and the caller runs CGAL's reader, whose quirks (an index read by `operator>>` into an int,
// then `ignore(256, ' ')`) stay where they are.
#ifndef MSSEG_IO_INTERNAL_PARSE_OBJ_TEXT_H
#define MSSEG_IO_INTERNAL_PARSE_OBJ_TEXT_H

#include <msseg/io/internal/explain_reader_failure.h>
#include <msseg/io/internal/text_cursor.h>

#include <algorithm>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace msseg::io {
namespace internal {

/// reads the index of the `f` line word `word` as `operator>>` into an int reads it, when the
/// word is plain: an optional '-', digits, then nothing or '/' and at most 254 more characters
/// (which `ignore(256, ' ')` skips with the space after them). An index of more than 9 digits
/// reads as 10^9, out of the range of any file.
inline bool read_plain_OBJ_index(std::string_view word, long long &index) {
  const std::size_t sign = !word.empty() && word[0] == '-' ? 1 : 0;
  std::size_t k = sign;
  while (k < word.size() && word[k] >= '0' && word[k] <= '9')
    ++k;
  if (k == sign || (k < word.size() && word[k] != '/') || word.size() - k > 254)
    return false;
  index = 0;
  for (std::size_t d = sign; d < k; ++d)
    index = std::min(10 * index + (word[d] - '0'), 1000000000LL);
  if (sign)
    index = -index;
  return true;
}

/// reads the words after `f` on `line` (from `i`) into `polygon` as CGAL's reader does, with
/// `points` vertices read so far; keeps the highest index met in `highest`, and sets `bad`
/// for an index 0 or a negative one reaching before the first vertex. Returns false when the
/// line is not plain.
inline bool read_plain_OBJ_face(std::string_view line, std::size_t i, std::size_t points,
                                std::vector<std::size_t> &polygon, long long &highest, bool &bad) {
  for (;;) {
    const std::string_view word = next_word_in(line, i);
    if (word.empty())
      return true;
    long long index = 0;
    if (!read_plain_OBJ_index(word, index))
      return false;
    // the word must end the line or be followed by a space: ignore(256, ' ') skips to one
    if (i < line.size() && line[i] != ' ') {
      std::size_t j = i;
      if (!next_word_in(line, j).empty())
        return false;
    }
    if (index < 1) { // relative to the vertices so far; 0 is no vertex at all
      bad = bad || index == 0 || static_cast<long long>(points) + index < 0;
      polygon.push_back(static_cast<std::size_t>(static_cast<long long>(points) + index));
    } else {
      polygon.push_back(static_cast<std::size_t>(index - 1));
      highest = std::max(highest, index - 1);
    }
  }
}

/// reads the plain OBJ text `text` into a polygon soup, as CGAL's `read_OBJ()` would; returns
/// false, with `points` and `polygons` in any state, when `text` is not plain or that reader
/// would fail on it.
/// \throws msseg::io::Input_error naming the line of a vertex with fewer than 3 coordinates,
///         and the face, line and index of an index out of range (0, beyond the vertices, or
///         a negative one reaching before the first vertex).
template <class Point>
bool parse_plain_OBJ_text(const std::string &text, std::vector<Point> &points,
                          std::vector<std::vector<std::size_t>> &polygons) {
  const std::string_view all(text);
  long long highest = -1;
  bool bad = false;
  std::size_t line_number = 0;
  for (std::size_t begin = 0; begin < all.size();) {
    std::size_t end = all.find('\n', begin);
    if (end == std::string_view::npos)
      end = all.size();
    const std::string_view line = all.substr(begin, end - begin);
    begin = end + 1;
    ++line_number;
    std::size_t i = 0;
    const std::string_view keyword = next_word_in(line, i);
    if (keyword == "v") {
      double xyz[3] = {0, 0, 0};
      for (int c = 0; c < 3; ++c) {
        const std::string_view word = next_word_in(line, i);
        if (word.empty())
          fail_file("OBJ", "vertex " + std::to_string(points.size()) + " (line " +
                               std::to_string(line_number) + ") has " + std::to_string(c) +
                               (c == 1 ? " coordinate" : " coordinates") + ", not 3");
        if (word[0] == '+' || classify_number(word, xyz[c]) != Number_kind::number)
          return false;
      }
      points.emplace_back(xyz[0], xyz[1], xyz[2]);
    } else if (keyword == "f") {
      if (!read_plain_OBJ_face(line, i, points.size(), polygons.emplace_back(), highest, bad))
        return false;
    } else if (!(keyword.empty() || keyword[0] == '#' || keyword == "vt" || keyword == "vn" ||
                 keyword == "o" || keyword == "g" || keyword == "s" || keyword == "usemtl" ||
                 keyword == "mtllib")) {
      return false;
    }
  }
  if (bad || highest >= static_cast<long long>(points.size()))
    throw_if_OBJ_index_out_of_range(text);
  return !points.empty() && !polygons.empty() && !bad &&
         highest < static_cast<long long>(points.size());
}

} // namespace internal
} // namespace msseg::io

#endif // MSSEG_IO_INTERNAL_PARSE_OBJ_TEXT_H
