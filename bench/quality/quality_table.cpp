// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
#include "quality_table.h"

#include <algorithm>
#include <cstdio>
#include <sstream>

namespace quality {

std::string to_markdown(const Table &table) {
  std::ostringstream out;
  out << "### " << table.title << "\n\n";
  if (!table.note.empty())
    out << table.note << "\n\n";
  if (table.header.empty())
    return out.str();
  auto line = [&](const std::vector<std::string> &cells) {
    out << "|";
    for (const std::string &cell : cells)
      out << " " << cell << " |";
    out << "\n";
  };
  line(table.header);
  out << "|";
  for (std::size_t i = 0; i < table.header.size(); ++i)
    out << (i == 0 ? "---|" : "---:|");
  out << "\n";
  for (const auto &row : table.rows)
    line(row);
  out << "\n";
  return out.str();
}

std::string format_score(std::optional<double> value, int digits) {
  if (!value)
    return "err";
  char text[32];
  std::snprintf(text, sizeof text, "%.*f", digits, *value);
  return text;
}

Score_table::Score_table(std::string title, std::string note, std::vector<std::string> methods) {
  table_.title = std::move(title);
  table_.note = std::move(note);
  table_.header = {"case", "faces", "N"};
  counts_charts_ = std::find(methods.begin(), methods.end(), "auto-count") != methods.end();
  if (counts_charts_)
    table_.header.push_back("N auto");
  table_.header.insert(table_.header.end(), methods.begin(), methods.end());
}

void Score_table::add(const std::string &group, const std::string &name, std::size_t faces,
                      std::size_t charts, const std::vector<std::optional<double>> &scores,
                      std::optional<std::size_t> found) {
  std::vector<std::string> row = {name, std::to_string(faces), std::to_string(charts)};
  if (counts_charts_)
    row.push_back(found ? std::to_string(*found) : "err");
  for (const auto &s : scores)
    row.push_back(format_score(s));
  table_.rows.push_back(row);
  auto it =
      std::find_if(groups_.begin(), groups_.end(), [&](const Group &g) { return g.name == group; });
  if (it == groups_.end()) {
    groups_.push_back({group, 0, std::vector<double>(scores.size(), 0.),
                       std::vector<std::size_t>(scores.size(), 0)});
    it = groups_.end() - 1;
  }
  ++it->cases;
  if (found) {
    ++it->found;
    it->exact += *found == charts;
    it->close += 4 * (std::max(*found, charts) - std::min(*found, charts)) <= charts;
  }
  for (std::size_t m = 0; m < scores.size(); ++m)
    if (scores[m]) {
      it->sums[m] += *scores[m];
      ++it->counts[m];
    }
}

Table Score_table::table() const {
  Table out = table_;
  for (const Group &g : groups_) {
    std::vector<std::string> row = {
        "**mean, " + g.name + "** (" + std::to_string(g.cases) + " cases)", "", ""};
    if (counts_charts_)
      row.push_back("exact " + std::to_string(g.exact) + "/" + std::to_string(g.found) + ", ±25% " +
                    std::to_string(g.close) + "/" + std::to_string(g.found));
    for (std::size_t m = 0; m < g.sums.size(); ++m)
      row.push_back(g.counts[m] ? "**" + format_score(g.sums[m] / double(g.counts[m])) + "**"
                                : "err");
    out.rows.push_back(row);
  }
  return out;
}

} // namespace quality
