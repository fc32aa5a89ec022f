// gnc-attitude-planner: holds, eigenaxis and OPM/TCOPM maneuvers on the GN&C bus.
#include "attitude_planner_service.hpp"
#include "frames/attitude_arg.hpp"

int main(int argc, char** argv) {
  using namespace gnc;
  CLI::App app{"gnc-attitude-planner: plans and streams attitude/command every control tick", "gnc-attitude-planner"};
  runtime::ServiceOptions common;
  runtime::add_service_options(app, common);
  services::AttitudePlannerOptions options;
  app.add_option("--initial-hold", options.initial_hold, "Attitude held from the first tick (without a checkpoint)")->capture_default_str();
  app.add_option("--completion-tolerance-deg", options.completion_tolerance_deg,
                 "A maneuver is COMPLETED only if the measured end attitude is this close to the target (else FAILED)")
      ->check(CLI::Range(0.01, 10.0))->capture_default_str();
  auto& o = options.optimal;
  app.add_option("--optimal-lead-s", o.now_lead_s, "OPM/TCOPM --start now: start this many sim seconds after acceptance")
      ->check(CLI::Range(0.0, 86400.0))->capture_default_str();
  app.add_option("--optimal-segments", o.segments, "OPM/TCOPM Hermite-Simpson segments")->check(CLI::Range(4, 2000))->capture_default_str();
  app.add_option("--optimal-perturbed-starts", o.perturbed_starts_per_direction,
                 "OPM perturbed starts per direction, besides the two eigenaxis starts")->check(CLI::Range(0, 8))->capture_default_str();
  app.add_flag("--optimal-beta-sweep", o.beta_sweep, "Screen OPM/TCOPM plans over the beta sweep too (slower)");
  app.add_flag("--optimal-mesh-check", o.mesh_check, "Screen OPM/TCOPM plans with the mesh check (re-solves at 2N segments)");
  return runtime::service_main(app, argc, argv, "gnc-attitude-planner", common, [&](bus::Bus& bus, const config::IssConfig& config) {
    try {
      frames::parse_attitude(options.initial_hold);
    } catch (const std::invalid_argument& e) {
      throw runtime::StartupError(std::string("--initial-hold: ") + e.what());
    }
    runtime::ServiceRuntime rt(bus, "gnc-attitude-planner", common);
    services::AttitudePlannerService service(rt, config, options);
    return service.run();
  });
}
