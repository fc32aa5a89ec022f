// gnc-ephemeris: the simulation clock and orbit/sun ephemeris of the GN&C bus.
#include "ephemeris_service.hpp"
#include "spacecraft/actuator_sim.hpp"

#include <sstream>

int main(int argc, char** argv) {
  using namespace gnc;
  CLI::App app{"gnc-ephemeris: clock master publishing ephemeris/state every control tick", "gnc-ephemeris"};
  runtime::ServiceOptions common;
  runtime::add_service_options(app, common);
  services::EphemerisOptions options;
  double beta_deg = 0.0;
  app.add_option("--time-scale", options.time_scale, "0 = lockstep (deterministic), 1 = real time, S = accelerated")
      ->check(CLI::Range(0.0, 10000.0))->capture_default_str();
  auto* rate = app.add_option("--rate-hz", options.rate_hz, "Control rate, Hz (default: configuration)")->check(CLI::Range(1.0, 100.0));
  auto* beta = app.add_option("--beta-deg", beta_deg, "Synthetic geometry at this beta, orbit noon at t = 0 (default: dated scenario)")
                   ->check(CLI::Range(-90.0, 90.0));
  app.add_option("--wait-for", options.wait_for_readers, "ephemeris/state readers to wait for before tick 0 (secured: the lockstep peers of the topology among them; 0: none)")
      ->check(CLI::Range(0, 64))->capture_default_str();
  app.add_flag("--wait-for-observers", options.wait_for_observers,
               "Also wait before tick 0 for the topology's observers that read ephemeris/state (the recorder)");
  app.add_option("--start-timeout-s", options.start_timeout_s, "Start ticking after this long even if readers are missing")
      ->check(CLI::Range(0.0, 3600.0))->capture_default_str();
  app.add_option("--lockstep-timeout-s", options.lockstep_timeout_s, "Wall time a lockstep tick waits for a silent required peer")
      ->check(CLI::Range(0.1, 600.0))->capture_default_str();
  app.add_option("--thermal-lag-ticks", options.thermal_lag_ticks,
                 "Lockstep: tick k+1 waits for thermal/status k-N (0: strict lockstep; 1 takes the monitor off the critical path)")
      ->check(CLI::Range(0, 10))->capture_default_str();
  app.add_option("--pipeline-ticks", options.pipeline_ticks,
                 "Lockstep: tick k may be published once every peer answered tick k-N (0: strict lockstep; the run is "
                 "the same sample for sample at any N). N ticks must stay within the actuator's 1-s command look-ahead")
      ->check(CLI::Range(0, 32))->capture_default_str();
  app.add_option("--duration-s", options.duration_s, "Stop ticking after this sim time (0: never)")->check(CLI::Range(0.0, 1e9));
  app.add_option("--start-t-s", options.start_t_s,
                 "Sim time of the first tick, s (the geometry is the run's: e.g. just before the synthetic orbit's "
                 "second noon at one orbital period; a restart resumes from its checkpoint instead)")
      ->check(CLI::Range(0.0, 1e9))->capture_default_str();
  return runtime::service_main(app, argc, argv, "gnc-ephemeris", common, [&](bus::Bus& bus, const config::IssConfig& config) {
    if (!*rate) options.rate_hz = config.control_rate_hz;
    // The planner answers up to N ticks ahead of the vehicle, and the actuator refuses commands more than its
    // command timeout (1 s) ahead of its time: beyond that the commands of the run would depend on timing.
    const double look_ahead_s = spacecraft::ActuatorSimOptions{}.command_timeout_s;
    if (options.pipeline_ticks > 0 && options.pipeline_ticks >= look_ahead_s * options.rate_hz)
    {
      std::ostringstream why;
      why << "--pipeline-ticks " << options.pipeline_ticks << " at " << options.rate_hz << " Hz reaches the actuator's "
          << look_ahead_s << "-s command look-ahead (use fewer than " << look_ahead_s * options.rate_hz << ")";
      throw runtime::StartupError(why.str());
    }
    if (*beta) options.beta_deg = beta_deg;
    runtime::ServiceRuntime rt(bus, "gnc-ephemeris", common);
    services::EphemerisService service(rt, config, options);
    return service.run();
  });
}
