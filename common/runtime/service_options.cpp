#include "runtime/service_options.hpp"

#include <iostream>

#include "runtime/fault_injection.hpp"
#include "runtime/memory_policy.hpp"
#include "runtime/shutdown.hpp"
#include "runtime/topology.hpp"

namespace gnc::runtime {

void add_service_options(CLI::App& app, ServiceOptions& o) {
  app.add_option("--domain", o.domain_id, "DDS domain id")->check(CLI::Range(0, 200))->capture_default_str();
  app.add_option("--config", o.config_path, "Mission parameter file (JSON)")->capture_default_str();
  app.add_option("--dds-profiles", o.profiles_path, "Fast DDS XML profiles (default: $GNC_DDS_PROFILES or deploy/dds/profiles.xml)");
  app.add_option("--state-dir", o.state_dir,
                 "Directory of this service's checkpoint: restored at start, so a restart resumes (default: none, nothing persists)");
  app.add_option("--topology", o.topology_path, "Topology file: who reads and writes what (default: $GNC_TOPOLOGY or deploy/graph/topology.json)");
  app.add_option("--event-queue", o.event_queue_capacity, "Capacity of the logic thread's event queue (work beyond it is dropped and counted)")
      ->check(CLI::Range(16, 1 << 20))->capture_default_str();
  add_security_options(app, o.security);
}

void add_security_options(CLI::App& app, bus::BusSecurity& s) {
  app.add_option("--pki-dir", s.pki_dir,
                 "DDS-Security PKI made by deploy/security/make-pki.sh (default: $GNC_PKI_DIR, else "
                 "~/.local/state/iss-gnc/pki)");
  app.add_flag("--insecure", s.insecure,
               "Run WITHOUT DDS-Security (no authentication, access control or encryption; docs/security.md): for "
               "interop experiments only, said on every health sample");
  app.add_option("--udp-interface", s.udp_interface,
                 "Use UDP on the interface with this IPv4 address instead of loopback, to reach other hosts (default: "
                 "$GNC_UDP_INTERFACE, else loopback only; services of one host also share memory; docs/deployment.md)");
  app.add_option("--peer", s.peers,
                 "Another host's interface address to discover services on, unicast (repeat per host; default: "
                 "$GNC_PEERS, 'a;b')");
  app.add_option("--discovery-server", s.discovery_servers,
                 "Discover peers through this Fast DDS discovery server (IPv4:port; repeat for the backups, in server-id "
                 "order; default: $GNC_DISCOVERY_SERVERS, 'a:p;b:p', else peer-to-peer on this host; docs/deployment.md)");
  app.add_flag("--no-shared-memory", [&s](std::int64_t) { s.shared_memory = false; },
               "Talk UDP only (a participant on a host where no other service runs)");
}

bool parse_service_args(CLI::App& app, int argc, char** argv, int& exit_code) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    exit_code = app.exit(e);
    return false;
  } catch (const CLI::ParseError& e) {
    std::cerr << app.get_name() << ": error: " << e.what() << " (see --help)\n";
    exit_code = 2;
    return false;
  }
  return true;
}

int service_main(CLI::App& app, int argc, char** argv, const std::string& service, ServiceOptions& options,
                 const std::function<int(bus::Bus&, const config::IssConfig&)>& run) {
  apply_memory_policy();
  int exit_code = 0;
  if (!parse_service_args(app, argc, argv, exit_code)) return exit_code;
  if (options.topology_path.empty()) options.topology_path = default_topology_path();
  try {
    const auto config = config::load_config(options.config_path);
    install_shutdown_handlers();
    install_fault_injection();
    options.security.identity = service;
    bus::Bus bus({options.domain_id, options.profiles_path, service, options.security});
    return run(bus, config);
  } catch (const config::ConfigError& e) {
    std::cerr << service << ": configuration error: " << e.what() << '\n';
    return 2;
  } catch (const bus::SecurityConfigError& e) {
    std::cerr << service << ": security configuration error: " << e.what() << '\n';
    return 2;
  } catch (const TopologyError& e) {
    std::cerr << service << ": topology error: " << e.what() << '\n';
    return 2;
  } catch (const StartupError& e) {
    std::cerr << service << ": invalid option: " << e.what() << '\n';
    return 2;
  } catch (const std::exception& e) {
    std::cerr << service << ": error: " << e.what() << '\n';
    return 1;
  }
}

}  // namespace gnc::runtime
