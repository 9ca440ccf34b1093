// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// Scanning the text of a mesh file the way CGAL's ASCII readers do, for the byte checks that
// run before them: words, counts, numbers, and a cursor that knows its line for the messages.
#ifndef MSSEG_IO_INTERNAL_TEXT_CURSOR_H
#define MSSEG_IO_INTERNAL_TEXT_CURSOR_H

#include <msseg/io/input_error.h>

#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdlib>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

namespace msseg::io {
namespace internal {

/// throws the one-line `Input_error` "not a valid `format` file: `what`".
[[noreturn]] inline void fail_file(const std::string &format, const std::string &what) {
  throw Input_error("not a valid " + format + " file: " + what);
}

enum class Number_kind { number, nan, infinite, not_a_number };

/// what CGAL's ASCII double reader (`IO::iformat`) would make of `token`, conservatively:
/// `number` only when the token is made of the characters that reader accepts and parses in full.
inline Number_kind classify_number(const std::string &token, double &value) {
  std::string lower(token);
  for (char &c : lower)
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  std::size_t start = (!lower.empty() && (lower[0] == '-' || lower[0] == '+')) ? 1 : 0;
  const std::string body = lower.substr(start);
  if (body.rfind("nan", 0) == 0 || body.find("#ind") != std::string::npos ||
      body.find("#qnan") != std::string::npos)
    return Number_kind::nan;
  if (body.rfind("inf", 0) == 0 || body.find("#inf") != std::string::npos)
    return Number_kind::infinite;
  if (token.empty() || token.find_first_not_of("0123456789.eE+-") != std::string::npos)
    return Number_kind::not_a_number;
  char *end = nullptr;
  errno = 0;
  value = std::strtod(token.c_str(), &end);
  if (end != token.c_str() + token.size())
    return Number_kind::not_a_number;
  if (std::isinf(value))
    return Number_kind::infinite; // a finite literal beyond DBL_MAX, e.g. 1e999
  return Number_kind::number;
}

/// `classify_number()` without a copy: tokens made of the characters of decimal numbers alone
/// are read with `std::from_chars` (correctly rounded, as glibc's `strtod` that `operator>>`
/// calls); any other token, and any `from_chars` refuses or reads in part, goes the slow way.
inline Number_kind classify_number(std::string_view token, double &value) {
  if (!token.empty() && token[0] != '+' &&
      token.find_first_not_of("0123456789.eE+-") == std::string_view::npos) {
    const std::from_chars_result r =
        std::from_chars(token.data(), token.data() + token.size(), value);
    if (r.ec == std::errc() && r.ptr == token.data() + token.size() && std::isfinite(value))
      return Number_kind::number;
  }
  return classify_number(std::string(token), value);
}

/// `std::isspace` in the "C" locale, which CGAL's streams use, without a library call.
inline bool is_space(char c) {
  return c == ' ' || (c >= '\t' && c <= '\r');
}

/// the next white-space delimited word of `line` from `i` on ("" at the end); leaves `i` after it.
inline std::string_view next_word_in(std::string_view line, std::size_t &i) {
  while (i < line.size() && is_space(line[i]))
    ++i;
  const std::size_t begin = i;
  while (i < line.size() && !is_space(line[i]))
    ++i;
  return line.substr(begin, i - begin);
}

/// splits `line` on white space into `words`, views into `line` (cleared first).
inline void split_word_views(std::string_view line, std::vector<std::string_view> &words) {
  words.clear();
  std::size_t i = 0;
  for (std::string_view word = next_word_in(line, i); !word.empty(); word = next_word_in(line, i))
    words.push_back(word);
}

/// splits on white space.
inline std::vector<std::string> split_words(const std::string &line) {
  std::vector<std::string_view> views;
  split_word_views(line, views);
  return std::vector<std::string>(views.begin(), views.end());
}

/// a non-negative decimal count; one beyond 2^64 - 1 reads as that largest value, which no
/// file can hold.
inline bool parse_count(const std::string &word, std::size_t &value) {
  if (word.empty() || word.find_first_not_of("0123456789") != std::string::npos)
    return false;
  const std::from_chars_result r = std::from_chars(word.data(), word.data() + word.size(), value);
  if (r.ec == std::errc::result_out_of_range)
    value = static_cast<std::size_t>(-1);
  return true;
}

/// a cursor over the bytes that counts lines, for the messages.
struct Text_cursor {
  const std::string &text;
  std::size_t pos = 0;
  std::size_t line = 1;

  explicit Text_cursor(const std::string &t) : text(t) {}
  bool at_end() const { return pos >= text.size(); }
  void advance() {
    if (text[pos] == '\n')
      ++line;
    ++pos;
  }
  void skip_spaces() {
    while (!at_end() && is_space(text[pos]))
      advance();
  }
  void skip_to_next_line() {
    while (!at_end() && text[pos] != '\n')
      ++pos;
    if (!at_end())
      advance();
  }
  /// CGAL's `skip_comment_OFF`: white space and whole `#` lines.
  void skip_comments() {
    for (;;) {
      skip_spaces();
      if (at_end() || text[pos] != '#')
        return;
      skip_to_next_line();
    }
  }
  /// the rest of the line (without '\n'), like `std::getline`.
  std::string get_line() {
    std::size_t end = text.find('\n', pos);
    if (end == std::string::npos)
      end = text.size();
    std::string result = text.substr(pos, end - pos);
    pos = end;
    if (!at_end())
      advance();
    return result;
  }
  /// the next white-space delimited word, or "" at the end of the text.
  std::string next_word() {
    skip_spaces();
    const std::size_t begin = pos;
    while (!at_end() && !is_space(text[pos]))
      advance();
    return text.substr(begin, pos - begin);
  }
  std::string where() const { return "line " + std::to_string(line); }
};

/// "1 vertex", "2 vertices", "3 vertex copies", "4 faces": the counts of the report's lines.
inline std::string plural(std::size_t n, const std::string &word) {
  if (n == 1)
    return "1 " + word;
  if (word.size() >= 6 && word.compare(word.size() - 6, 6, "vertex") == 0)
    return std::to_string(n) + " " + word.substr(0, word.size() - 2) + "ices";
  if (word.size() >= 4 && word.compare(word.size() - 4, 4, "copy") == 0)
    return std::to_string(n) + " " + word.substr(0, word.size() - 1) + "ies";
  return std::to_string(n) + " " + word + "s";
}

} // namespace internal
} // namespace msseg::io

#endif // MSSEG_IO_INTERNAL_TEXT_CURSOR_H
