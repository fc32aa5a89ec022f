#include "table.hpp"

#include <algorithm>
#include <cstdio>

namespace gnc::analyze {
namespace {

// Display width of UTF-8 text: one column per code point (β, Γ, ° are two bytes each).
std::size_t display_width(const std::string& text) {
  std::size_t width = 0;
  for (const unsigned char c : text) width += (c & 0xC0) != 0x80;
  return width;
}

}  // namespace

void Table::print(std::ostream& out) const {
  std::vector<std::size_t> width(headers_.size());
  for (std::size_t c = 0; c < headers_.size(); ++c) {
    width[c] = display_width(headers_[c]);
    for (const auto& row : rows_) if (c < row.size()) width[c] = std::max(width[c], display_width(row[c]));
  }
  const auto line = [&](const std::vector<std::string>& cells) {
    for (std::size_t c = 0; c < headers_.size(); ++c) {
      const std::string cell = c < cells.size() ? cells[c] : "";
      const std::string pad(width[c] - display_width(cell), ' ');
      // Numbers right-aligned; an unnamed last column (bars, notes) left-aligned.
      out << (c ? "  " : "") << (c + 1 == headers_.size() && headers_[c].empty() ? cell + pad : pad + cell);
    }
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
