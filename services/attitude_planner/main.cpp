// gnc-attitude-planner: holds and eigenaxis maneuvers on the GN&C bus (DESIGN §8, §11).
#include <iostream>

#include "attitude_planner_service.hpp"
#include "bus/bus.hpp"
#include "bus/service_options.hpp"
#include "bus/shutdown.hpp"

int main(int argc, char** argv) {
  using namespace gnc;
  CLI::App app{"gnc-attitude-planner: plans and streams attitude/command every control tick", "gnc-attitude-planner"};
  bus::ServiceOptions common;
  bus::add_service_options(app, common);
  services::AttitudePlannerOptions options;
  app.add_option("--initial-hold", options.initial_hold, "Attitude held from the first tick")->capture_default_str();
  int exit_code = 0;
  if (!bus::parse_service_args(app, argc, argv, exit_code)) return exit_code;
  try {
    const auto config = config::load_config(common.config_path);
    bus::install_shutdown_handlers();
    bus::Bus bus({common.domain_id, common.profiles_path, "gnc-attitude-planner"});
    services::AttitudePlannerService service(bus, config, options);
    return service.run();
  } catch (const std::exception& e) {
    std::cerr << "gnc-attitude-planner: error: " << e.what() << '\n';
    return 2;
  }
}
