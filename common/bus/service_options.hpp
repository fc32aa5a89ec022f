#pragma once
// Options every service takes (DESIGN §13): --domain, --config, --dds-profiles; plus the loaded config.
#include <string>

#include <CLI/CLI.hpp>

#include "config/iss_config.hpp"

namespace gnc::bus {

struct ServiceOptions {
  int domain_id = 0;
  std::string config_path = config::default_config_path();
  std::string profiles_path;
};

void add_service_options(CLI::App& app, ServiceOptions& options);

// Parses argv; on --help prints and returns 0 in `exit_code`; on a bad option prints one line and sets 2.
// Returns true when the service should run.
bool parse_service_args(CLI::App& app, int argc, char** argv, int& exit_code);

}  // namespace gnc::bus
