// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// Naming the problem after one of CGAL's readers failed: they return `false` for NaN or
// infinite tokens and for OBJ indices out of range without saying why.
#ifndef MSSEG_IO_INTERNAL_EXPLAIN_READER_FAILURE_H
#define MSSEG_IO_INTERNAL_EXPLAIN_READER_FAILURE_H

#include <msseg/io/internal/text_cursor.h>

#include <cstddef>
#include <cstdlib>
#include <string>
#include <vector>

namespace msseg::io {
namespace internal {

/// on a failed ASCII read, names a NaN or infinite token if there is one (CGAL's readers
/// reject "nan" and "inf" without saying why).
inline void throw_if_non_finite_word(const std::string &bytes, const std::string &format) {
  Text_cursor in(bytes);
  while (!in.at_end()) {
    const std::string where = in.where();
    for (const std::string &word : split_words(in.get_line())) {
      double value = 0;
      Number_kind kind = classify_number(word, value);
      if (kind == Number_kind::nan)
        fail_file(format, "NaN coordinate, " + where);
      if (kind == Number_kind::infinite)
        fail_file(format, "infinite coordinate '" + word.substr(0, 30) + "', " + where);
    }
  }
}

/// after CGAL's OBJ reader failed: names the first face index that is out of range (0, beyond
/// the vertex count, or a negative index reaching before the first vertex), if any.
inline void throw_if_OBJ_index_out_of_range(const std::string &bytes) {
  std::size_t vertices = 0;
  {
    Text_cursor in(bytes);
    while (!in.at_end()) {
      const std::vector<std::string> words = split_words(in.get_line());
      if (!words.empty() && words[0] == "v")
        ++vertices;
    }
  }
  Text_cursor in(bytes);
  std::size_t face = 0, vertices_so_far = 0;
  while (!in.at_end()) {
    const std::string where = in.where();
    const std::vector<std::string> words = split_words(in.get_line());
    if (words.empty())
      continue;
    if (words[0] == "v")
      ++vertices_so_far;
    if (words[0] != "f")
      continue;
    for (std::size_t w = 1; w < words.size(); ++w) {
      const std::string index = words[w].substr(0, words[w].find('/'));
      const std::size_t sign = !index.empty() && (index[0] == '-' || index[0] == '+') ? 1 : 0;
      if (index.size() == sign || index.find_first_not_of("0123456789", sign) != std::string::npos)
        continue;
      // more than 18 digits: beyond any file, and beyond what strtoll reads
      const long long i = index.size() - sign > 18 ? (index[0] == '-' ? -1 : 1) * (1LL << 62)
                                                   : std::strtoll(index.c_str(), nullptr, 10);
      const bool in_range = i > 0 ? static_cast<std::size_t>(i) <= vertices
                                  : i < 0 && static_cast<std::size_t>(-i) <= vertices_so_far;
      const std::string head = "face " + std::to_string(face) + " (" + where +
                               ") has vertex index " + index.substr(0, 30) + ", out of range (";
      if (i == 0)
        fail_file("OBJ", head + "OBJ counts vertices from 1)");
      if (i < 0 && !in_range)
        fail_file("OBJ", head + "it counts back from the " + plural(vertices_so_far, "vertex") +
                             " before it)");
      if (!in_range)
        fail_file("OBJ", head + plural(vertices, "vertex") + ")");
    }
    ++face;
  }
}

} // namespace internal
} // namespace msseg::io

#endif // MSSEG_IO_INTERNAL_EXPLAIN_READER_FAILURE_H
