// gnc-actuator-sim: rigid-body ISS dynamics, attitude controller and thrusters on the GN&C bus.
#include "actuator_sim_service.hpp"
#include "frames/attitude_arg.hpp"

int main(int argc, char** argv) {
  using namespace gnc;
  CLI::App app{"gnc-actuator-sim: ISS dynamics, controller and thrusters; publishes attitude/state", "gnc-actuator-sim"};
  runtime::ServiceOptions common;
  runtime::add_service_options(app, common);
  services::ActuatorSimServiceOptions options;
  app.add_option("--initial-attitude", options.initial_attitude, "Attitude held in LVLH at the first tick (without a checkpoint)")->capture_default_str();
  app.add_option("--command-wait-s", options.command_wait_s, "Wall time to wait for a streaming planner's command")
      ->check(CLI::Range(0.0, 60.0))->capture_default_str();
  return runtime::service_main(app, argc, argv, "gnc-actuator-sim", common, [&](bus::Bus& bus, const config::IssConfig& config) {
    try {
      frames::parse_attitude(options.initial_attitude);
    } catch (const std::invalid_argument& e) {
      throw runtime::StartupError(std::string("--initial-attitude: ") + e.what());
    }
    runtime::ServiceRuntime rt(bus, "gnc-actuator-sim", common);
    services::ActuatorSimService service(rt, config, options);
    return service.run();
  });
}
