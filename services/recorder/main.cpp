// gnc-record: the flight recorder -- every sample of every topic into an SQLite recording (docs/recording.md).
#include "flight_recorder.hpp"

int main(int argc, char** argv) {
  using namespace gnc;
  CLI::App app{"gnc-record: records every sample of every topic of the bus into an SQLite file (docs/recording.md)", "gnc-record"};
  runtime::ServiceOptions common;
  // One reader of every stream at once: a deeper event queue and shared-memory port than a service needs.
  common.event_queue_capacity = 1 << 17;
  common.security.shm_port_queue_capacity = 16384;
  runtime::add_service_options(app, common);
  services::RecorderOptions options;
  app.add_option("--out", options.out_path, "Recording file (SQLite); refused if it exists, unless --append")->required();
  app.add_flag("--append", options.append, "Continue an existing recording (or start it): what a restarted recorder does");
  return runtime::service_main(app, argc, argv, "gnc-record", common, [&](bus::Bus& bus, const config::IssConfig&) {
    runtime::ServiceRuntime rt(bus, "gnc-record", common);
    services::FlightRecorder recorder(rt, options);
    return recorder.run();
  });
}
