// gnc-replay: a flight recording republished on a replay domain at its sim timing (docs/recording.md, "Replay").
// Exit codes: 0 replayed, 2 bad input (file, topic, a domain outside the replay domains), 1 runtime failure.
#include <iostream>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "bus/bus.hpp"
#include "replayer.hpp"
#include "runtime/service_options.hpp"
#include "runtime/shutdown.hpp"
#include "runtime/topology.hpp"

int main(int argc, char** argv) {
  using namespace gnc;
  CLI::App app{"gnc-replay: republishes a gnc-record recording on a replay domain at its sim timing, scaled or as fast as "
               "possible (docs/recording.md)", "gnc-replay"};
  replay::ReplayOptions o;
  o.security.identity = "replay";
  o.security.shared_memory = false;  // it exits when the recording ends: UDP only (bus/security.hpp says why)
  bool json = false;
  app.add_option("recording", o.recording, "Recording file written by gnc-record")->required();
  app.add_option("--domain", o.domain_id, "Replay domain (the topology's replay domains only)")->required();
  app.add_option("--dds-profiles", o.profiles, "Fast DDS XML profiles (default: $GNC_DDS_PROFILES or deploy/dds/profiles.xml)");
  app.add_option("--speed", o.speed, "Sim seconds per wall second")->capture_default_str();
  app.add_flag("--as-fast-as-possible", o.as_fast_as_possible, "No pacing: every sample as soon as the readers keep up");
  app.add_option("--topics", o.topics, "Only these topics (default: every recorded topic)")->delimiter(',');
  app.add_option("--from-sim-s", o.from_sim_s, "Only samples stamped at or after this sim time");
  app.add_option("--to-sim-s", o.to_sim_s, "Only samples stamped at or before this sim time");
  app.add_option("--wait-readers-s", o.wait_readers_s, "Wall seconds to wait for a first reader before replaying")
      ->check(CLI::Range(0.0, 3600.0))
      ->capture_default_str();
  app.add_flag("--json", json, "Print the summary as one JSON object");
  runtime::add_security_options(app, o.security);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);
    std::cerr << "gnc-replay: error: " << e.what() << " (see --help)\n";
    return 2;
  }
  runtime::install_shutdown_handlers();
  try {
    const auto s = replay::replay(o);
    std::uint64_t total = 0, failed = 0;
    for (const auto& [_, n] : s.published) total += n;
    for (const auto& [_, n] : s.failed) failed += n;
    if (json) {
      std::cout << nlohmann::json{{"published", s.published}, {"failed", s.failed}, {"samples", total},
                                  {"sim_start_s", s.sim_start_s}, {"sim_end_s", s.sim_end_s}, {"wall_s", s.wall_s},
                                  {"interrupted", s.interrupted}}
                       .dump()
                << '\n';
    } else {
      std::cout << "gnc-replay: " << total << " samples (" << failed << " failed) of sim t " << s.sim_start_s << " .. "
                << s.sim_end_s << " s in " << s.wall_s << " s wall" << (s.interrupted ? " (interrupted)" : "") << '\n';
    }
    return failed > 0 ? 1 : 0;
  } catch (const std::invalid_argument& e) {
    std::cerr << "gnc-replay: error: " << e.what() << '\n';
    return 2;
  } catch (const runtime::TopologyError& e) {
    std::cerr << "gnc-replay: error: " << e.what() << '\n';
    return 2;
  } catch (const bus::SecurityConfigError& e) {
    std::cerr << "gnc-replay: error: " << e.what() << '\n';
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "gnc-replay: error: " << e.what() << '\n';
    return 1;
  }
}
