// gnc-thermal-monitor: streaming static-sun-vector (SSV) metrics and alarms on the GN&C bus.
#include "thermal_monitor_service.hpp"

int main(int argc, char** argv) {
  using namespace gnc;
  CLI::App app{"gnc-thermal-monitor: SSV rate and dwell metrics of the flown attitude; raises and clears SSV alarms", "gnc-thermal-monitor"};
  runtime::ServiceOptions common;
  runtime::add_service_options(app, common);
  return runtime::service_main(app, argc, argv, "gnc-thermal-monitor", common, [&](bus::Bus& bus, const config::IssConfig& config) {
    runtime::ServiceRuntime rt(bus, "gnc-thermal-monitor", common);
    services::ThermalMonitorService service(rt, config);
    return service.run();
  });
}
