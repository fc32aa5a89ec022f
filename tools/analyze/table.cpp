#include "table.hpp"

#include <algorithm>
#include <cstdio>
#include <iomanip>

namespace gnc::analyze {

void Table::print(std::ostream& out) const {
  std::vector<std::size_t> width(headers_.size());
  for (std::size_t c = 0; c < headers_.size(); ++c) {
    width[c] = headers_[c].size();
    for (const auto& row : rows_) if (c < row.size()) width[c] = std::max(width[c], row[c].size());
  }
  const auto line = [&](const std::vector<std::string>& cells) {
    for (std::size_t c = 0; c < headers_.size(); ++c)
      out << (c ? "  " : "") << std::setw(static_cast<int>(width[c])) << (c < cells.size() ? cells[c] : "");
    out << '\n';
  };
  line(headers_);
  std::vector<std::string> rule;
  for (const std::size_t w : width) rule.emplace_back(w, '-');
  line(rule);
  for (const auto& row : rows_) line(row);
}

std::string fixed(double value, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, value);
  return buf;
}

std::string yes_no(bool flag) { return flag ? "YES" : "no"; }

}  // namespace gnc::analyze
