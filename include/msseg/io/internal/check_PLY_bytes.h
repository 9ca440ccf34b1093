// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// Structural check of PLY bytes, run before CGAL 5.5's `read_PLY()` sees them. That reader
// trusts the file: a huge count or list length reaches `resize()`, a `property` line before
// any `element` calls `back()` on an empty vector, and a coordinate declared as an integer
// dereferences a null pointer. The header is parsed first, then the ASCII or binary data is
// walked so that every list length is bounded by what remains of the file.
#ifndef MSSEG_IO_INTERNAL_CHECK_PLY_BYTES_H
#define MSSEG_IO_INTERNAL_CHECK_PLY_BYTES_H

#include <msseg/io/internal/text_cursor.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace msseg::io {
namespace internal {

/// a property of a PLY element, as declared in the header.
struct Ply_property {
  std::string name;
  std::string type;      // scalar type, or the item type of a list
  std::string size_type; // empty for a scalar
};

struct Ply_element {
  std::string name;
  std::size_t count = 0;
  std::vector<Ply_property> properties;
};

/// the header of a PLY file and where its data starts.
struct Ply_header {
  bool ascii = false;
  bool big_endian = false;
  std::vector<Ply_element> elements;
  std::size_t data_begin = 0; ///< offset of the first byte after `end_header`
  std::size_t data_line = 1;  ///< the line there, for the messages
};

/// bytes of a PLY scalar type, or 0 for an unknown one (the types CGAL's reader knows).
inline std::size_t ply_type_size(const std::string &type) {
  if (type == "char" || type == "int8" || type == "uchar" || type == "uint8")
    return 1;
  if (type == "short" || type == "int16" || type == "ushort" || type == "uint16")
    return 2;
  if (type == "int" || type == "int32" || type == "uint" || type == "uint32" || type == "float" ||
      type == "float32")
    return 4;
  if (type == "double" || type == "float64")
    return 8;
  return 0;
}

inline bool ply_is_float(const std::string &type) {
  return type == "float" || type == "float32" || type == "double" || type == "float64";
}

inline bool ply_is_signed(const std::string &type) {
  return type == "char" || type == "int8" || type == "short" || type == "int16" || type == "int" ||
         type == "int32";
}

/// the property declared by the header line `words` (which starts with "property").
inline Ply_property parse_PLY_property(const std::vector<std::string> &words,
                                       const std::string &where) {
  Ply_property property;
  if (words.size() >= 5 && words[1] == "list") {
    property.size_type = words[2];
    property.type = words[3];
    property.name = words[4];
    if (ply_type_size(property.size_type) == 0 || ply_is_float(property.size_type))
      fail_file("PLY", "list length type '" + property.size_type.substr(0, 30) +
                           "' is not an integer type, " + where);
  } else if (words.size() >= 3 && words[1] != "list") {
    property.type = words[1];
    property.name = words[2];
  } else {
    fail_file("PLY", "bad property declaration, " + where);
  }
  if (ply_type_size(property.type) == 0)
    fail_file("PLY", "unsupported property type '" + property.type.substr(0, 30) + "', " + where);
  return property;
}

/// checks what CGAL's reader assumes of the declared elements: properties for every
/// non-empty element, and float or double coordinates `x`, `y`, `z` for the vertices.
inline void check_PLY_elements(const std::vector<Ply_element> &elements) {
  for (const Ply_element &element : elements) {
    if (element.count > 0 && element.properties.empty())
      fail_file("PLY", "element '" + element.name.substr(0, 30) + "' has no properties");
    if (element.name != "vertex" && element.name != "vertices")
      continue;
    for (const char *axis : {"x", "y", "z"}) {
      auto it = std::find_if(element.properties.begin(), element.properties.end(),
                             [&](const Ply_property &p) { return p.name == axis; });
      // CGAL dereferences a null pointer when a coordinate is not a float or a double.
      if (it == element.properties.end() || !it->size_type.empty() || !ply_is_float(it->type))
        fail_file("PLY", std::string("the vertex element needs a float or double property '") +
                             axis + "'");
    }
  }
}

/// parses and checks the header of the PLY file `bytes`.
inline Ply_header read_PLY_header(const std::string &bytes) {
  Text_cursor in(bytes);
  if (in.get_line().substr(0, 3) != "ply")
    fail_file("PLY", "the first line is not 'ply'");
  const std::vector<std::string> format = split_words(in.get_line());
  if (format.size() < 3 || format[0] != "format")
    fail_file("PLY", "line 2 is not 'format <ascii|binary_little_endian|binary_big_endian> 1.0'");
  Ply_header header;
  header.ascii = format[1] == "ascii";
  header.big_endian = format[1] == "binary_big_endian";
  if (!header.ascii && !header.big_endian && format[1] != "binary_little_endian")
    fail_file("PLY", "unknown format '" + format[1].substr(0, 30) + "'");
  for (;;) {
    if (in.at_end())
      fail_file("PLY", "no 'end_header' line");
    const std::string where = in.where();
    const std::vector<std::string> words = split_words(in.get_line());
    if (words.empty())
      fail_file("PLY", "empty header " + where); // CGAL's reader stops there
    if (words[0] == "end_header")
      break;
    if (words[0] == "element") {
      Ply_element element;
      if (words.size() < 3 || !parse_count(words[2], element.count))
        fail_file("PLY", "bad element declaration, " + where);
      element.name = words[1];
      header.elements.push_back(element);
    } else if (words[0] == "property") {
      if (header.elements.empty())
        fail_file("PLY", "'property' before any 'element', " + where);
      header.elements.back().properties.push_back(parse_PLY_property(words, where));
    }
    // comment, obj_info and unknown keywords are skipped, as CGAL does.
  }
  check_PLY_elements(header.elements);
  header.data_begin = in.pos;
  header.data_line = in.line;
  return header;
}

/// checks the ASCII word `word` just read at `data` as a value of the PLY type `type`;
/// returns its value. `what` names it in the messages.
inline double check_PLY_ascii_value(const std::string &word, const std::string &type,
                                    const std::string &what, const Text_cursor &data) {
  double value = 0;
  const Number_kind kind = classify_number(word, value);
  if (ply_is_float(type)) {
    if (kind == Number_kind::nan)
      fail_file("PLY", what + " is NaN");
    if (kind == Number_kind::infinite)
      fail_file("PLY", what + " is infinite");
    if (kind != Number_kind::number)
      fail_file("PLY", what + ": '" + word.substr(0, 30) + "' is not a number, " + data.where());
    return value;
  }
  // integers must be plain digits within the type's range (CGAL reads them with >>)
  const bool digits =
      word.find_first_not_of("0123456789", word[0] == '-' ? 1 : 0) == std::string::npos &&
      word.size() < 12 && word != "-";
  const double size = static_cast<double>(ply_type_size(type));
  const double max =
      ply_is_signed(type) ? std::pow(2.0, 8 * size - 1) - 1 : std::pow(2.0, 8 * size) - 1;
  const double min = ply_is_signed(type) ? -max - 1 : 0;
  if (!digits || kind != Number_kind::number || value < min || value > max)
    fail_file("PLY",
              what + ": '" + word.substr(0, 30) + "' is not a " + type + ", " + data.where());
  return value;
}

/// the next word of ASCII PLY data at `data`, which must not be at the end.
inline std::string next_PLY_word(Text_cursor &data, const std::string &what) {
  std::string word = data.next_word();
  if (word.empty())
    fail_file("PLY", "the data ends inside " + what + " (truncated file?)");
  return word;
}

/// walks the ASCII data of `bytes` declared by `header`, checking every value.
inline void check_PLY_ascii_data(const std::string &bytes, const Ply_header &header) {
  Text_cursor data(bytes);
  data.pos = header.data_begin;
  data.line = header.data_line;
  for (const Ply_element &element : header.elements)
    for (std::size_t i = 0; i < element.count; ++i)
      for (const Ply_property &p : element.properties) {
        const std::string what =
            element.name.substr(0, 30) + " " + std::to_string(i) + " " + p.name.substr(0, 30);
        if (p.size_type.empty()) {
          check_PLY_ascii_value(next_PLY_word(data, what), p.type, what, data);
          continue;
        }
        const double length =
            check_PLY_ascii_value(next_PLY_word(data, what), p.size_type, what + " length", data);
        if (length < 0 || length > static_cast<double>(bytes.size() - data.pos))
          fail_file("PLY", what + " has length " + std::to_string(static_cast<long long>(length)) +
                               ", beyond the end of the file");
        for (std::size_t j = 0; j < static_cast<std::size_t>(length); ++j)
          check_PLY_ascii_value(next_PLY_word(data, what), p.type, what, data);
      }
}

/// the integer of PLY type `type` stored at `bytes[pos]`, in the file's byte order.
inline long long read_PLY_integer(const std::string &bytes, std::size_t pos,
                                  const std::string &type, bool big_endian) {
  const std::size_t size = ply_type_size(type);
  unsigned char raw[8] = {0};
  std::memcpy(raw, bytes.data() + pos, size);
  if (big_endian)
    std::reverse(raw, raw + size);
  std::uint64_t u = 0;
  for (std::size_t b = 0; b < size; ++b)
    u |= static_cast<std::uint64_t>(raw[b]) << (8 * b);
  if (ply_is_signed(type) && (u >> (8 * size - 1)) != 0)
    return static_cast<long long>(u) - static_cast<long long>(std::uint64_t(1) << (8 * size));
  return static_cast<long long>(u);
}

/// walks the binary data of `bytes` declared by `header`: every value and list within the file.
inline void check_PLY_binary_data(const std::string &bytes, const Ply_header &header) {
  std::size_t pos = header.data_begin;
  for (const Ply_element &element : header.elements)
    for (std::size_t i = 0; i < element.count; ++i)
      for (const Ply_property &p : element.properties) {
        const std::string what = element.name.substr(0, 30) + " " + std::to_string(i);
        const std::size_t head = ply_type_size(p.size_type.empty() ? p.type : p.size_type);
        if (bytes.size() - pos < head)
          fail_file("PLY", "the data ends inside " + what + " (truncated file?)");
        if (p.size_type.empty()) {
          pos += head;
          continue;
        }
        const long long length = read_PLY_integer(bytes, pos, p.size_type, header.big_endian);
        pos += head;
        if (length < 0 ||
            static_cast<unsigned long long>(length) > (bytes.size() - pos) / ply_type_size(p.type))
          fail_file("PLY", what + " has a list of length " + std::to_string(length) +
                               ", beyond the end of the file");
        pos += static_cast<std::size_t>(length) * ply_type_size(p.type);
      }
}

/// checks a PLY file's header and walks its data, so that CGAL's reader meets no undefined
/// or unbounded case: every list length is checked against the bytes (or words) that remain.
/// \throws msseg::io::Input_error naming the problem.
inline void check_PLY_bytes(const std::string &bytes) {
  const Ply_header header = read_PLY_header(bytes);
  if (header.ascii)
    check_PLY_ascii_data(bytes, header);
  else
    check_PLY_binary_data(bytes, header);
}

} // namespace internal
} // namespace msseg::io

#endif // MSSEG_IO_INTERNAL_CHECK_PLY_BYTES_H
