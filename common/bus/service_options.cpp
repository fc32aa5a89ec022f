#include "bus/service_options.hpp"

#include <iostream>

namespace gnc::bus {

void add_service_options(CLI::App& app, ServiceOptions& o) {
  app.add_option("--domain", o.domain_id, "DDS domain id")->check(CLI::Range(0, 200))->capture_default_str();
  app.add_option("--config", o.config_path, "Mission parameter file (JSON)")->capture_default_str();
  app.add_option("--dds-profiles", o.profiles_path, "Fast DDS XML profiles (default: $GNC_DDS_PROFILES or deploy/dds/profiles.xml)");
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

}  // namespace gnc::bus
