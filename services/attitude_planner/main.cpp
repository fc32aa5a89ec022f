// gnc-attitude-planner: holds, eigenaxis and OPM/TCOPM maneuvers on the GN&C bus (DESIGN §8, §11).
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
  auto& o = options.optimal;
  app.add_option("--optimal-lead-s", o.now_lead_s, "OPM/TCOPM --start now: start this many sim seconds after acceptance")
      ->check(CLI::Range(0.0, 86400.0))->capture_default_str();
  app.add_option("--optimal-segments", o.segments, "OPM/TCOPM Hermite-Simpson segments")->check(CLI::Range(4, 2000))->capture_default_str();
  app.add_option("--optimal-perturbed-starts", o.perturbed_starts_per_direction,
                 "OPM perturbed starts per direction, besides the two eigenaxis starts")->check(CLI::Range(0, 8))->capture_default_str();
  app.add_flag("--optimal-beta-sweep", o.beta_sweep, "Screen OPM/TCOPM plans over the beta sweep too (slower)");
  app.add_flag("--optimal-mesh-check", o.mesh_check, "Screen OPM/TCOPM plans with the mesh check (re-solves at 2N segments)");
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
