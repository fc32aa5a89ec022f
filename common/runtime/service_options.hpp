#pragma once
// Options every service takes (--domain, --config, --dds-profiles, --state-dir, --topology, --pki-dir, --insecure,
// --udp-interface) and the common
// main(): parse, load the configuration, create the participant, run; exit codes 0 (stopped), 1 (runtime
// failure: the launcher restarts it), 2 (bad option or configuration: the launcher does not).
#include <functional>
#include <stdexcept>
#include <string>

#include <CLI/CLI.hpp>

#include "bus/bus.hpp"
#include "config/iss_config.hpp"

namespace gnc::runtime {

// A bad option value found when the service checks its options (exit 2, like a parse error).
struct StartupError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct ServiceOptions {
  int domain_id = 0;
  std::string config_path = config::default_config_path();
  std::string profiles_path;
  std::string state_dir;        // checkpoints; empty: nothing persists across a restart
  std::string topology_path;    // empty: default_topology_path()
  std::size_t event_queue_capacity = 8192;
  bus::BusSecurity security;    // identity: the service's name
};

void add_service_options(CLI::App& app, ServiceOptions& options);
// --pki-dir, --insecure, --udp-interface (also used by gnc-ground and the benchmarks).
void add_security_options(CLI::App& app, bus::BusSecurity& security);

// Parses argv; on --help prints and returns 0 in `exit_code`; on a bad option prints one line and sets 2.
// Returns true when the service should run.
bool parse_service_args(CLI::App& app, int argc, char** argv, int& exit_code);

// The whole main() of a service after its own options were added to `app`: parses, loads the configuration,
// installs the shutdown handlers, creates the participant named `service` and calls `run(bus, config)`.
// Configuration, topology and StartupError exit 2; any other
// failure exits 1 with the reason on stderr.
int service_main(CLI::App& app, int argc, char** argv, const std::string& service, ServiceOptions& options,
                 const std::function<int(bus::Bus&, const config::IssConfig&)>& run);

}  // namespace gnc::runtime
