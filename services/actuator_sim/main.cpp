// gnc-actuator-sim: rigid-body ISS dynamics, attitude controller and thrusters on the GN&C bus (DESIGN §9).
#include <iostream>

#include "actuator_sim_service.hpp"
#include "bus/bus.hpp"
#include "bus/service_options.hpp"
#include "bus/shutdown.hpp"

int main(int argc, char** argv) {
  using namespace gnc;
  CLI::App app{"gnc-actuator-sim: ISS dynamics, controller and thrusters; publishes attitude/state", "gnc-actuator-sim"};
  bus::ServiceOptions common;
  bus::add_service_options(app, common);
  services::ActuatorSimServiceOptions options;
  app.add_option("--initial-attitude", options.initial_attitude, "Attitude held in LVLH at the first tick")->capture_default_str();
  app.add_option("--command-wait-s", options.command_wait_s, "Wall time to wait for a streaming planner's command")
      ->check(CLI::Range(0.0, 60.0))->capture_default_str();
  int exit_code = 0;
  if (!bus::parse_service_args(app, argc, argv, exit_code)) return exit_code;
  try {
    const auto config = config::load_config(common.config_path);
    bus::install_shutdown_handlers();
    bus::Bus bus({common.domain_id, common.profiles_path, "gnc-actuator-sim"});
    services::ActuatorSimService service(bus, config, options);
    return service.run();
  } catch (const std::exception& e) {
    std::cerr << "gnc-actuator-sim: error: " << e.what() << '\n';
    return 2;
  }
}
