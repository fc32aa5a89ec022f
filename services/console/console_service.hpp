#pragma once
// gnc-console: the operator console (docs/console.md). An observer on the bus (its own identity reads what the page
// shows and writes only its health); commands go out through a second participant with the operator's identity
// (ground-operator), and only for page requests that carry the operator token. The view is a ConsoleModel
// (common/console) fed on the logic thread; ~4 times a wall second it is published to the LiveFeed the browsers
// stream from.
//
// Topics: in ephemeris/state, attitude/state, attitude/command, thermal/status, thermal/alarm, plan/maneuver,
// ground/command, ground/ack, system/health; out system/health (and ground/command as ground-operator).
#include <chrono>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "bus/bus.hpp"
#include "config/iss_config.hpp"
#include "console/console_model.hpp"
#include "console_http.hpp"
#include "gnc_attitudePubSubTypes.h"
#include "gnc_ephemerisPubSubTypes.h"
#include "gnc_groundPubSubTypes.h"
#include "gnc_healthPubSubTypes.h"
#include "gnc_planPubSubTypes.h"
#include "gnc_thermalPubSubTypes.h"
#include "live_feed.hpp"
#include "runtime/service_runtime.hpp"

namespace gnc::services {

struct ConsoleOptions {
  std::string listen = "auto";  // HOST:PORT; auto = 127.0.0.1:(8000 + domain)
  std::string web_root;
  std::string chart_js = "/usr/share/javascript/chart.js/chart.min.js";
  std::string url_file;         // the operator's address with the token, written 0600 (default: state dir/console.url)
  std::string recording;        // a flight recording to start the view from, if it exists (default: state dir/recording.db3)
  std::chrono::milliseconds update_period{250};
};

class ConsoleService {
 public:
  // `operator_bus`: the ground-operator participant, or nullptr (view only, `why_not` says why).
  ConsoleService(runtime::ServiceRuntime& rt, const config::IssConfig& config, ConsoleOptions options, bus::Bus* operator_bus,
                 std::string why_not);
  ~ConsoleService();
  int run();

 private:
  CommandReply command(const nlohmann::json& request);
  void publish();
  std::string detail() const;

  runtime::ServiceRuntime& rt_;
  ConsoleOptions options_;
  console::ConsoleModel model_;
  LiveFeed feed_;
  std::vector<std::shared_ptr<void>> readers_;
  std::unique_ptr<bus::Writer<gnc::GroundCommand, gnc::GroundCommandPubSubType>> command_writer_;
  std::mutex command_mutex_;
  std::uint64_t command_seq_ = 0;
  std::string token_;
  std::string why_not_;  // view only: why
  std::unique_ptr<ConsoleHttp> http_;
  std::uint64_t series_generation_ = 0, series_next_ = 0, predicted_sent_ = 0;
  std::chrono::steady_clock::time_point last_publish_{};
  std::chrono::steady_clock::time_point started_ = std::chrono::steady_clock::now();
};

}  // namespace gnc::services
