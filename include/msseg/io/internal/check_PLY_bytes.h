// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// Structural check of PLY bytes, run before CGAL 5.5's `read_PLY()` sees them. That reader
// trusts the file: a huge count or list length reaches `resize()`, a `property` line before
// any `element` calls `back()` on an empty vector, and a coordinate declared as an integer
// dereferences a null pointer. The header is parsed first, then the ASCII or binary data is
// walked so that every list length is bounded by what remains of the file. The walks hand the
// values they check on, so that `parse_PLY_bytes()` reads the file in the same pass.
#ifndef MSSEG_IO_INTERNAL_CHECK_PLY_BYTES_H
#define MSSEG_IO_INTERNAL_CHECK_PLY_BYTES_H

#include <msseg/io/internal/text_cursor.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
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

/// a property's type, resolved once per element so that the data walks compare no strings.
struct Ply_value_type {
  std::size_t size = 0; ///< bytes in binary
  bool is_float = false;
  bool is_signed = false;
  double min = 0, max = 0; ///< an integer type's range

  explicit Ply_value_type(const std::string &type)
      : size(ply_type_size(type)), is_float(ply_is_float(type)), is_signed(ply_is_signed(type)) {
    max = is_signed ? std::pow(2.0, 8 * size - 1) - 1 : std::pow(2.0, 8 * size) - 1;
    min = is_signed ? -max - 1 : 0;
  }
};

/// how the data walks see one property: its type, and for a list the type of its length.
struct Ply_property_layout {
  Ply_value_type value; ///< a scalar's type, or a list's item type
  Ply_value_type length;
  bool is_list = false;

  explicit Ply_property_layout(const Ply_property &p)
      : value(p.type), length(p.size_type.empty() ? p.type : p.size_type),
        is_list(!p.size_type.empty()) {}
};

inline std::vector<Ply_property_layout> ply_layouts(const Ply_element &element) {
  return std::vector<Ply_property_layout>(element.properties.begin(), element.properties.end());
}

/// what the data walks hand on of the values they check, to a reader that keeps some of
/// them; this one keeps none (the check alone). `k` is the property's index in its element,
/// `word` an ASCII value as written, `value` its number, `at` a binary value's bytes.
struct Ply_values_ignored {
  void begin_element(std::size_t /*element*/) {}
  void ascii_scalar(std::size_t /*k*/, std::string_view /*word*/, double /*value*/) {}
  void ascii_list(std::size_t /*k*/, std::size_t /*length*/) {}
  void ascii_list_item(std::size_t /*k*/, std::string_view /*word*/, double /*value*/) {}
  void binary_scalar(std::size_t /*k*/, const char * /*at*/) {}
  void binary_list(std::size_t /*k*/, const char * /*at*/, std::size_t /*length*/) {}
  void end_item() {}
};

/// checks the ASCII word `word` as a value of the type `type`; returns its value. `what()`
/// names it and `where()` its line in the messages (built only for them).
template <class What, class Where>
double check_PLY_ascii_value(std::string_view word, const std::string &type,
                             const Ply_value_type &layout, const What &what, const Where &where) {
  double value = 0;
  const Number_kind kind = classify_number(word, value);
  if (layout.is_float) {
    if (kind == Number_kind::nan)
      fail_file("PLY", what() + " is NaN");
    if (kind == Number_kind::infinite)
      fail_file("PLY", what() + " is infinite");
    if (kind != Number_kind::number)
      fail_file("PLY",
                what() + ": '" + std::string(word.substr(0, 30)) + "' is not a number, " + where());
    return value;
  }
  // integers must be plain digits within the type's range (CGAL reads them with >>)
  const bool digits =
      word.find_first_not_of("0123456789", word[0] == '-' ? 1 : 0) == std::string_view::npos &&
      word.size() < 12 && word != "-";
  if (!digits || kind != Number_kind::number || value < layout.min || value > layout.max)
    fail_file("PLY", what() + ": '" + std::string(word.substr(0, 30)) + "' is not a " + type +
                         ", " + where());
  return value;
}

/// walks the ASCII data of `bytes` declared by `header`, checking every value and handing it
/// to `values`. Messages name the line, counted only for them.
template <class Values>
void walk_PLY_ascii_data(const std::string &bytes, const Ply_header &header, Values &values) {
  const std::string_view text(bytes);
  std::size_t pos = header.data_begin;
  const auto where = [&] {
    return "line " + std::to_string(header.data_line + static_cast<std::size_t>(std::count(
                                                           text.begin() + header.data_begin,
                                                           text.begin() + pos, '\n')));
  };
  for (std::size_t e = 0; e < header.elements.size(); ++e) {
    const Ply_element &element = header.elements[e];
    const std::vector<Ply_property_layout> layouts = ply_layouts(element);
    values.begin_element(e);
    for (std::size_t i = 0; i < element.count; ++i) {
      for (std::size_t k = 0; k < layouts.size(); ++k) {
        const Ply_property &p = element.properties[k];
        const auto what = [&] {
          return element.name.substr(0, 30) + " " + std::to_string(i) + " " + p.name.substr(0, 30);
        };
        const auto next_word = [&] {
          const std::string_view word = next_word_in(text, pos);
          if (word.empty())
            fail_file("PLY", "the data ends inside " + what() + " (truncated file?)");
          return word;
        };
        if (!layouts[k].is_list) {
          const std::string_view word = next_word();
          values.ascii_scalar(k, word,
                              check_PLY_ascii_value(word, p.type, layouts[k].value, what, where));
          continue;
        }
        const double length = check_PLY_ascii_value(
            next_word(), p.size_type, layouts[k].length, [&] { return what() + " length"; }, where);
        if (length < 0 || length > static_cast<double>(bytes.size() - pos))
          fail_file("PLY", what() + " has length " +
                               std::to_string(static_cast<long long>(length)) +
                               ", beyond the end of the file");
        values.ascii_list(k, static_cast<std::size_t>(length));
        for (std::size_t j = 0; j < static_cast<std::size_t>(length); ++j) {
          const std::string_view word = next_word();
          values.ascii_list_item(
              k, word, check_PLY_ascii_value(word, p.type, layouts[k].value, what, where));
        }
      }
      values.end_item();
    }
  }
}

/// the integer of `size` bytes stored at `at`, signed or not, in the file's byte order.
inline long long read_PLY_integer(const char *at, std::size_t size, bool is_signed,
                                  bool big_endian) {
  unsigned char raw[8] = {0};
  std::memcpy(raw, at, size);
  if (big_endian)
    std::reverse(raw, raw + size);
  std::uint64_t u = 0;
  for (std::size_t b = 0; b < size; ++b)
    u |= static_cast<std::uint64_t>(raw[b]) << (8 * b);
  if (is_signed && (u >> (8 * size - 1)) != 0)
    return static_cast<long long>(u) - static_cast<long long>(std::uint64_t(1) << (8 * size));
  return static_cast<long long>(u);
}

/// walks the binary data of `bytes` declared by `header`, checking that every value and list
/// lies within the file and handing it to `values`.
template <class Values>
void walk_PLY_binary_data(const std::string &bytes, const Ply_header &header, Values &values) {
  std::size_t pos = header.data_begin;
  for (std::size_t e = 0; e < header.elements.size(); ++e) {
    const Ply_element &element = header.elements[e];
    const std::vector<Ply_property_layout> layouts = ply_layouts(element);
    values.begin_element(e);
    for (std::size_t i = 0; i < element.count; ++i) {
      const auto what = [&] { return element.name.substr(0, 30) + " " + std::to_string(i); };
      for (std::size_t k = 0; k < layouts.size(); ++k) {
        const Ply_property_layout &layout = layouts[k];
        const std::size_t head = layout.is_list ? layout.length.size : layout.value.size;
        if (bytes.size() - pos < head)
          fail_file("PLY", "the data ends inside " + what() + " (truncated file?)");
        if (!layout.is_list) {
          values.binary_scalar(k, bytes.data() + pos);
          pos += head;
          continue;
        }
        const long long length =
            read_PLY_integer(bytes.data() + pos, head, layout.length.is_signed, header.big_endian);
        pos += head;
        if (length < 0 ||
            static_cast<unsigned long long>(length) > (bytes.size() - pos) / layout.value.size)
          fail_file("PLY", what() + " has a list of length " + std::to_string(length) +
                               ", beyond the end of the file");
        values.binary_list(k, bytes.data() + pos, static_cast<std::size_t>(length));
        pos += static_cast<std::size_t>(length) * layout.value.size;
      }
      values.end_item();
    }
  }
}

/// checks a PLY file's header and walks its data, so that CGAL's reader meets no undefined
/// or unbounded case: every list length is checked against the bytes (or words) that remain.
/// \throws msseg::io::Input_error naming the problem.
inline void check_PLY_bytes(const std::string &bytes) {
  const Ply_header header = read_PLY_header(bytes);
  Ply_values_ignored ignored;
  if (header.ascii)
    walk_PLY_ascii_data(bytes, header, ignored);
  else
    walk_PLY_binary_data(bytes, header, ignored);
}

} // namespace internal
} // namespace msseg::io

#endif // MSSEG_IO_INTERNAL_CHECK_PLY_BYTES_H
