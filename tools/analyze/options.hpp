#pragma once
// Options shared by every gnc-analyze subcommand, and the numeric-option helper that rejects NaN and
// out-of-range values with a message naming the option.
#include <memory>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "config/iss_config.hpp"

namespace gnc::analyze {

struct GlobalOptions {
  std::string config_path = config::default_config_path();
  bool json = false;
  // Loaded on first use, so that `--help` works without a configuration file.
  const config::IssConfig& config();

 private:
  std::optional<config::IssConfig> loaded_;
};

// Adds a floating-point option checked to be finite and within [lo, hi].
CLI::Option* add_number(CLI::App* app, const std::string& name, double& value, double lo, double hi,
                        const std::string& description);

// Prints the JSON object (one per invocation) on stdout.
void print_json(const nlohmann::json& j);

}  // namespace gnc::analyze
