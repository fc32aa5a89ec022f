// gnc-thermal-monitor: live static-sun-vector monitoring and alarms (DESIGN §6).
#include <iostream>

#include "bus/bus.hpp"
#include "bus/service_options.hpp"
#include "bus/shutdown.hpp"
#include "thermal_monitor_service.hpp"

int main(int argc, char** argv) {
  using namespace gnc;
  CLI::App app{"gnc-thermal-monitor: streaming SSV metrics, thermal/status and thermal/alarm", "gnc-thermal-monitor"};
  bus::ServiceOptions common;
  bus::add_service_options(app, common);
  int exit_code = 0;
  if (!bus::parse_service_args(app, argc, argv, exit_code)) return exit_code;
  try {
    const auto config = config::load_config(common.config_path);
    bus::install_shutdown_handlers();
    bus::Bus bus({common.domain_id, common.profiles_path, "gnc-thermal-monitor"});
    services::ThermalMonitorService service(bus, config);
    return service.run();
  } catch (const std::exception& e) {
    std::cerr << "gnc-thermal-monitor: error: " << e.what() << '\n';
    return 2;
  }
}
