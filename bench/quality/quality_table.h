// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// The quality benchmark's tables: one per case family, written as Markdown.
#ifndef MSSEG_BENCH_QUALITY_TABLE_H
#define MSSEG_BENCH_QUALITY_TABLE_H

#include <optional>
#include <string>
#include <vector>

namespace quality {

/// A titled table with a note under the title.
struct Table {
  std::string title;
  std::string note;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
};

/// the table as Markdown: a level-3 heading, the note, the pipe table (none without a header).
std::string to_markdown(const Table &table);

/// `value` with `digits` decimals, or "err" when there is none.
std::string format_score(std::optional<double> value, int digits = 3);

/// Scores per case and method, with a mean row per group of cases (e.g. a noise level).
/// Among the methods, "auto-count" adds the column "N auto": the number of charts it found.
class Score_table {
public:
  Score_table(std::string title, std::string note, std::vector<std::string> methods);
  /// one case: its group, name, face count, N, a score per method (none if it failed) and
  /// the charts auto-count found (none if it did not run or failed).
  void add(const std::string &group, const std::string &name, std::size_t faces, std::size_t charts,
           const std::vector<std::optional<double>> &scores,
           std::optional<std::size_t> found = std::nullopt);
  /// the cases, then "mean, GROUP" for every group in first-seen order; in "N auto", how many
  /// of the group's counts are exact and how many within 25 % of N.
  Table table() const;

private:
  struct Group {
    std::string name;
    std::size_t cases = 0;
    std::vector<double> sums;
    std::vector<std::size_t> counts;
    std::size_t found = 0, exact = 0, close = 0; // auto-count: runs, exact, within 25 %
  };
  Table table_;
  bool counts_charts_ = false;
  std::vector<Group> groups_;
};

} // namespace quality

#endif
