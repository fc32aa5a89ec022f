#pragma once
// The console's HTTP side (docs/console.md): the page and its scripts, the live stream (Server-Sent Events), the
// whole view as JSON, and commands. It listens on loopback by default. Commands need the operator token (a bearer
// token, fresh per run, in a 0600 file and the address the console prints): without it, or with another one, 403.
// Requests whose Host is not this listener are refused too, so a web page elsewhere cannot reach the console by
// re-pointing a DNS name at 127.0.0.1.
#include <atomic>
#include <functional>
#include <memory>
#include <string>
#include <thread>

#include <nlohmann/json.hpp>

#include "live_feed.hpp"

namespace httplib {
class Server;
}

namespace gnc::services {

struct HttpOptions {
  std::string host = "127.0.0.1";
  int port = 0;                  // 0: any free port
  std::string web_root;          // index.html, console.js, console.css
  std::string chart_js;          // Chart.js (Debian libjs-chart.js), served as /vendor/chart.min.js
  std::string token;             // the operator token
  std::size_t max_streams = 16;  // live streams at once (each holds one HTTP thread)
};

// What a command request got: an HTTP status and a JSON body.
struct CommandReply {
  int status = 202;
  nlohmann::json body;
};
using CommandHandler = std::function<CommandReply(const nlohmann::json& request)>;

class ConsoleHttp {
 public:
  // Reads the page's files (StartupError-like std::runtime_error naming a missing one) and binds (std::runtime_error
  // when the address is taken or invalid).
  ConsoleHttp(HttpOptions options, LiveFeed& feed, CommandHandler on_command);
  ~ConsoleHttp();
  ConsoleHttp(const ConsoleHttp&) = delete;
  ConsoleHttp& operator=(const ConsoleHttp&) = delete;

  int port() const { return port_; }
  std::string url() const;  // http://host:port/
  void stop();

 private:
  void routes();
  bool host_allowed(const std::string& host_header) const;

  HttpOptions options_;
  LiveFeed& feed_;
  CommandHandler on_command_;
  std::unique_ptr<httplib::Server> server_;
  std::string index_html_, console_js_, console_css_, chart_js_;
  std::atomic<std::size_t> streams_{0};
  int port_ = 0;
  std::thread thread_;
};

}  // namespace gnc::services
