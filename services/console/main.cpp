// gnc-console: the operator console, a web page served on loopback (docs/console.md).
#include <iostream>

#include "console_service.hpp"
#include "paths/data_dir.hpp"

int main(int argc, char** argv) {
  using namespace gnc;
  CLI::App app{"gnc-console: the operator console -- a live web page of the bus (sim time, services, maneuver, SSV curves, "
               "alarms, command history) that commands as the operator with a per-run token (docs/console.md)",
               "gnc-console"};
  runtime::ServiceOptions common;
  runtime::add_service_options(app, common);
  services::ConsoleOptions options;
  options.web_root = paths::data_dir() / "console" / "web";
  std::string operator_identity = "ground-operator";
  bool view_only = false;
  app.add_option("--listen", options.listen, "HOST:PORT to serve the page on, or auto: 127.0.0.1 and port 8000 + domain")
      ->capture_default_str();
  app.add_option("--web-root", options.web_root, "Directory of the page (index.html, console.js, console.css)")->capture_default_str();
  app.add_option("--chart-js", options.chart_js, "Chart.js to serve (Debian package libjs-chart.js)")->capture_default_str();
  app.add_option("--url-file", options.url_file,
                 "Write the operator's address, with its token, to this file (mode 0600; default: <state-dir>/console.url)");
  app.add_option("--recording", options.recording,
                 "Flight recording to start the view from when it exists (default: <state-dir>/recording.db3): the history, "
                 "alarms, plan and chart of a running graph");
  app.add_option("--operator-identity", operator_identity, "Identity the console commands as (its PKI certificate)")->capture_default_str();
  app.add_flag("--view-only", view_only, "Do not command: no operator participant, every command request gets 503");
  return runtime::service_main(app, argc, argv, "gnc-console", common, [&](bus::Bus& bus, const config::IssConfig& config) {
    if (options.url_file.empty() && !common.state_dir.empty()) options.url_file = common.state_dir + "/console.url";
    if (options.recording.empty() && !common.state_dir.empty()) options.recording = common.state_dir + "/recording.db3";
    runtime::ServiceRuntime rt(bus, "gnc-console", common);
    // Commands go out as the operator, from a participant of their own: the console's identity only reads.
    std::unique_ptr<bus::Bus> operator_bus;
    std::string why_not = view_only ? "started with --view-only" : "";
    if (!view_only) {
      bus::BusOptions o;
      o.domain_id = common.domain_id;
      o.profiles_path = common.profiles_path;
      o.participant_name = operator_identity;  // peers name a sender by its participant
      o.security = common.security;
      o.security.identity = operator_identity;
      o.security.shm_port_queue_capacity = 0;
      try {
        operator_bus = std::make_unique<bus::Bus>(o);
      } catch (const std::exception& e) {
        why_not = std::string("no operator participant: ") + e.what();
        rt.log().warn("view only: " + why_not);
      }
    }
    services::ConsoleService console(rt, config, options, operator_bus.get(), why_not);
    return console.run();
  });
}
