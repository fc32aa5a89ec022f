#include "options.hpp"

#include <cmath>
#include <iostream>
#include <sstream>

namespace gnc::analyze {

const config::IssConfig& GlobalOptions::config() {
  if (!loaded_) loaded_ = config::load_config(config_path);
  return *loaded_;
}

CLI::Option* add_number(CLI::App* app, const std::string& name, double& value, double lo, double hi,
                        const std::string& description) {
  std::ostringstream range;
  range << "[" << lo << ", " << hi << "]";
  const std::string range_text = range.str();
  return app->add_option(name, value, description + " " + range_text)
      ->check(CLI::Validator(
          [lo, hi, range_text](std::string& input) -> std::string {
            double x = 0.0;
            try {
              std::size_t used = 0;
              x = std::stod(input, &used);
              if (used != input.size()) return "'" + input + "' is not a number";
            } catch (const std::exception&) {
              return "'" + input + "' is not a number";
            }
            if (!std::isfinite(x)) return "'" + input + "' is not finite";
            if (x < lo || x > hi) return input + " is outside " + range_text;
            return "";
          },
          "NUMBER in " + range_text, "finite_range"));
}

void print_json(const nlohmann::json& j) { std::cout << j.dump(2) << '\n'; }

}  // namespace gnc::analyze
