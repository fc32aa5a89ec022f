#include "cli/subcommand_hint.hpp"

#include <algorithm>
#include <numeric>

namespace gnc::cli {

std::size_t edit_distance(const std::string& a, const std::string& b) {
  // Optimal string alignment distance: three rows suffice.
  std::vector<std::size_t> before(b.size() + 1), prev(b.size() + 1), cur(b.size() + 1);
  std::iota(prev.begin(), prev.end(), std::size_t{0});
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) cur[j] = std::min(cur[j], before[j - 2] + 1);
    }
    before = prev;
    prev = cur;
  }
  return prev[b.size()];
}

std::optional<std::string> unknown_subcommand(const CLI::App& app, const std::vector<std::string>& args) {
  std::vector<std::string> names;
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) names.push_back(sub->get_name());
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& word = args[i];
    if (word == "--") break;
    if (word.size() > 1 && word[0] == '-') {
      // An option: skip its value when it takes one and it is not attached (--opt=value).
      if (word.find('=') != std::string::npos) continue;
      const CLI::Option* opt = app.get_option_no_throw(word);
      if (opt != nullptr && opt->get_items_expected_min() > 0) ++i;
      continue;
    }
    if (std::find(names.begin(), names.end(), word) != names.end()) return std::nullopt;
    std::string best;
    std::size_t best_distance = 0;
    for (const std::string& n : names) {
      const std::size_t d = edit_distance(word, n);
      if (best.empty() || d < best_distance) {
        best = n;
        best_distance = d;
      }
    }
    std::string message = "unknown subcommand '" + word + "'";
    if (!best.empty() && best_distance <= std::max<std::size_t>(2, best.size() / 3)) message += "; did you mean '" + best + "'?";
    std::string list;
    for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
    return message + " (subcommands: " + list + ")";
  }
  return std::nullopt;
}

}  // namespace gnc::cli
