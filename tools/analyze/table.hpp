#pragma once
// Readable fixed-width tables for the human output of gnc-analyze.
#include <ostream>
#include <string>
#include <vector>

namespace gnc::analyze {

class Table {
 public:
  explicit Table(std::vector<std::string> headers) : headers_(std::move(headers)) {}
  void add_row(std::vector<std::string> cells) { rows_.push_back(std::move(cells)); }
  void print(std::ostream& out) const;

 private:
  std::vector<std::string> headers_;
  std::vector<std::vector<std::string>> rows_;
};

std::string fixed(double value, int decimals);
std::string yes_no(bool flag);

}  // namespace gnc::analyze
