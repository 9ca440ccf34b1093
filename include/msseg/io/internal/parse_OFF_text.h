// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// Reading ASCII OFF from memory in one pass that checks every byte it trusts: header, counts
// against the file size, then one line per vertex and one per face, the way CGAL 5.5's
// `File_scanner_OFF` reads them. That reader trusted the file (a huge count reached
// `resize()`, a face size such as `-1` or `1e300` was cast from double to size_t, colour
// entries were read past the numbers of a line); this one refuses all of that with one-line
// messages and reads the same numbers: coordinates with `std::from_chars`, correctly rounded
// like the `strtod` behind `operator>>`, and indices as CGAL did, as doubles cast to size_t.
#ifndef MSSEG_IO_INTERNAL_PARSE_OFF_TEXT_H
#define MSSEG_IO_INTERNAL_PARSE_OFF_TEXT_H

#include <msseg/io/internal/text_cursor.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace msseg::io {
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
    if (!parse_count(in.next_word(), count))
      fail_file(
          "OFF",
          "the header needs three counts (vertices, faces, edges) as non-negative integers, " +
              in.where());
  const std::size_t nv = counts[0], nf = counts[1];
  // A vertex line takes at least 6 bytes ("0 0 0\n"), a face line 2 ("0\n"): this bounds
  // what is reserved from the header. The first two tests keep the sum from overflowing.
  const std::size_t remaining = in.text.size() - in.pos;
  if (nv > remaining || nf > remaining || 6 * nv + 2 * nf > remaining + 1)
    fail_file("OFF", "the header announces " + std::to_string(nv) + " vertices and " +
                         std::to_string(nf) + " faces, more than the remaining " +
                         std::to_string(remaining) + " bytes can hold (truncated file?)");
  return {{nv, nf}};
}

/// splits the next line of data at `in` that is not a comment, without its trailing comment,
/// into `words` (views into the text), and sets `line` to its line number; `k` of `n` `items`
/// were read before (for the message of a truncated file).
inline void next_OFF_line(Text_cursor &in, std::size_t k, std::size_t n, const char *items,
                          std::vector<std::string_view> &words, std::size_t &line) {
  in.skip_comments();
  if (in.at_end())
    fail_file("OFF", "the file ends after " + std::to_string(k) + " of " + std::to_string(n) + " " +
                         items + " (truncated file?)");
  line = in.line;
  const std::string_view text(in.text);
  std::size_t end = text.find('\n', in.pos);
  if (end == std::string_view::npos)
    end = text.size();
  std::string_view rest = text.substr(in.pos, end - in.pos);
  rest = rest.substr(0, rest.find('#'));
  in.pos = end;
  if (!in.at_end())
    in.advance();
  split_word_views(rest, words);
}

/// the label of the messages about item `k` on line `line`: "vertex 3 (line 7)".
inline std::string OFF_item(const char *item, std::size_t k, std::size_t line) {
  return std::string(item) + " " + std::to_string(k) + " (line " + std::to_string(line) + ")";
}

/// reads the `nv` vertex lines at `in` into `points`: three finite numbers each (more entries,
/// such as colours, are ignored).
template <class Point>
void read_OFF_vertex_lines(Text_cursor &in, std::size_t nv, std::vector<Point> &points) {
  std::vector<std::string_view> words;
  points.reserve(nv);
  for (std::size_t v = 0; v < nv; ++v) {
    std::size_t line = 0;
    next_OFF_line(in, v, nv, "vertices", words, line);
    double xyz[3] = {0, 0, 0};
    for (std::size_t c = 0; c < 3; ++c) {
      if (c >= words.size())
        fail_file("OFF", OFF_item("vertex", v, line) + " has fewer than 3 coordinates");
      const std::string shown(words[c].substr(0, 30));
      switch (classify_number(words[c], xyz[c])) {
      case Number_kind::nan:
        fail_file("OFF", OFF_item("vertex", v, line) + " has a NaN coordinate");
      case Number_kind::infinite:
        fail_file("OFF",
                  OFF_item("vertex", v, line) + " has an infinite coordinate ('" + shown + "')");
      case Number_kind::not_a_number:
        fail_file("OFF", OFF_item("vertex", v, line) + ": '" + shown + "' is not a number");
      case Number_kind::number:
        break;
      }
    }
    points.emplace_back(xyz[0], xyz[1], xyz[2]);
  }
}

/// the entry `word` of a face line as CGAL read it (a double cast to size_t), when it is an
/// exact non-negative integer below 2^32; plain digits are read directly.
inline bool read_OFF_integer(std::string_view word, std::size_t &result) {
  if (!word.empty() && word.size() <= 9 &&
      word.find_first_not_of("0123456789") == std::string_view::npos) {
    result = 0;
    for (char c : word)
      result = 10 * result + static_cast<std::size_t>(c - '0');
    return true;
  }
  double value = 0;
  if (classify_number(word, value) != Number_kind::number || !(value >= 0) ||
      !(value < 4294967296.0) || std::floor(value) != value)
    return false;
  result = static_cast<std::size_t>(value);
  return true;
}

/// reads the `nf` face lines at `in` into `polygons`: a size, then that many indices below
/// `nv` (more entries, such as colours, are ignored).
inline void read_OFF_face_lines(Text_cursor &in, std::size_t nf, std::size_t nv,
                                std::vector<std::vector<std::size_t>> &polygons) {
  std::vector<std::string_view> words;
  polygons.reserve(nf);
  for (std::size_t f = 0; f < nf; ++f) {
    std::size_t line = 0, size = 0;
    next_OFF_line(in, f, nf, "faces", words, line);
    if (words.empty() || !read_OFF_integer(words[0], size))
      fail_file("OFF", OFF_item("face", f, line) + " does not start with a vertex count");
    std::vector<std::size_t> &polygon = polygons.emplace_back();
    polygon.reserve(std::min(size, words.size()));
    for (std::size_t j = 1; j <= size; ++j) {
      std::size_t index = 0;
      if (j >= words.size())
        fail_file("OFF", OFF_item("face", f, line) + " announces " + std::to_string(size) +
                             " vertices but lists " + std::to_string(words.size() - 1));
      if (!read_OFF_integer(words[j], index))
        fail_file("OFF", OFF_item("face", f, line) + ": vertex index '" +
                             std::string(words[j].substr(0, 30)) +
                             "' is not a non-negative integer");
      if (index >= nv)
        fail_file("OFF", OFF_item("face", f, line) + " has vertex index " + std::to_string(index) +
                             ", out of range (" + std::to_string(nv) + " vertices)");
      polygon.push_back(index);
    }
  }
}

/// reads the ASCII OFF `text` into a polygon soup. Colours, normals and texture coordinates
/// (`COFF`, `NOFF`, `STOFF`, ...) are ignored; binary, homogeneous and n-dimensional OFF are
/// refused. Returns false where CGAL's `read_OFF()` failed on such text: a file without faces
/// whose last vertex line ends without a line break (its stream hit the end in that line).
/// \throws msseg::io::Input_error naming the problem and the line.
template <class Point>
bool parse_OFF_text(const std::string &text, std::vector<Point> &points,
                    std::vector<std::vector<std::size_t>> &polygons) {
  Text_cursor in(text);
  std::size_t keyword_begin = 0;
  read_OFF_keyword(in, keyword_begin);
  const std::array<std::size_t, 2> counts = read_OFF_counts(in);
  read_OFF_vertex_lines(in, counts[0], points);
  if (counts[0] > 0 && counts[1] == 0 && in.at_end() && text.back() != '\n')
    return false;
  read_OFF_face_lines(in, counts[1], counts[0], polygons);
  return true;
}

} // namespace internal
} // namespace msseg::io

#endif // MSSEG_IO_INTERNAL_PARSE_OFF_TEXT_H
