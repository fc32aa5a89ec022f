#include "console_http.hpp"

#include <httplib.h>

#include <algorithm>
#include <fstream>
#include <vector>
#include <sstream>
#include <stdexcept>

namespace gnc::services {
namespace {

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Constant time in the length of the expected token: the comparison says nothing about how much of a guess was right.
bool same_token(const std::string& given, const std::string& expected) {
  unsigned char diff = given.size() == expected.size() ? 0 : 1;
  for (std::size_t i = 0; i < expected.size(); ++i) diff |= static_cast<unsigned char>(expected[i] ^ (i < given.size() ? given[i] : 0));
  return diff == 0;
}

void reply_json(httplib::Response& res, int status, const nlohmann::json& body) {
  res.status = status;
  res.set_content(body.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace), "application/json");
}

}  // namespace

ConsoleHttp::ConsoleHttp(HttpOptions options, LiveFeed& feed, CommandHandler on_command)
    : options_(std::move(options)), feed_(feed), on_command_(std::move(on_command)), server_(std::make_unique<httplib::Server>()) {
  index_html_ = read_file(options_.web_root + "/index.html");
  console_js_ = read_file(options_.web_root + "/console.js");
  console_css_ = read_file(options_.web_root + "/console.css");
  chart_js_ = read_file(options_.chart_js);
  // The default pool (8 threads) would let 8 open live streams starve every other request.
  const std::size_t threads = options_.max_streams + 8;
  server_->new_task_queue = [threads] { return new httplib::ThreadPool(threads); };
  server_->set_payload_max_length(64 * 1024);
  routes();
  if (options_.port == 0) {
    port_ = server_->bind_to_any_port(options_.host);
    if (port_ < 0) throw std::runtime_error("cannot listen on " + options_.host + " (any port)");
  } else {
    if (!server_->bind_to_port(options_.host, options_.port))
      throw std::runtime_error("cannot listen on " + options_.host + ":" + std::to_string(options_.port) + " (in use, or not an address of this host)");
    port_ = options_.port;
  }
  thread_ = std::thread([this] { server_->listen_after_bind(); });
}

ConsoleHttp::~ConsoleHttp() { stop(); }

void ConsoleHttp::stop() {
  feed_.close();
  server_->stop();
  if (thread_.joinable()) thread_.join();
}

std::string ConsoleHttp::url() const {
  const bool v6 = options_.host.find(':') != std::string::npos;
  return "http://" + (v6 ? "[" + options_.host + "]" : options_.host) + ":" + std::to_string(port_) + "/";
}

bool ConsoleHttp::host_allowed(const std::string& host) const {
  // The names this listener answers to: its own address, and loopback's usual spellings.
  std::vector<std::string> names = {options_.host, "localhost", "127.0.0.1", "[::1]"};
  if (options_.host.find(':') != std::string::npos) names.push_back(std::string("[").append(options_.host).append("]"));
  const std::string port = std::string(":").append(std::to_string(port_));
  return std::any_of(names.begin(), names.end(), [&](const std::string& n) { return host == std::string(n).append(port); });
}

void ConsoleHttp::routes() {
  auto& s = *server_;
  s.set_default_headers({{"X-Content-Type-Options", "nosniff"},
                         {"Cache-Control", "no-store"},
                         {"Content-Security-Policy", "default-src 'self'; style-src 'self' 'unsafe-inline'; img-src 'self' data:"}});
  s.set_pre_routing_handler([this](const httplib::Request& req, httplib::Response& res) {
    if (host_allowed(req.get_header_value("Host"))) return httplib::Server::HandlerResponse::Unhandled;
    reply_json(res, 403, {{"error", "Host '" + req.get_header_value("Host") + "' is not this console's address"}});
    return httplib::Server::HandlerResponse::Handled;
  });
  const auto file = [](const std::string& body, const char* type) {
    return [&body, type](const httplib::Request&, httplib::Response& res) { res.set_content(body, type); };
  };
  s.Get("/", file(index_html_, "text/html; charset=utf-8"));
  s.Get("/index.html", file(index_html_, "text/html; charset=utf-8"));
  s.Get("/console.js", file(console_js_, "text/javascript; charset=utf-8"));
  s.Get("/console.css", file(console_css_, "text/css; charset=utf-8"));
  s.Get("/vendor/chart.min.js", file(chart_js_, "text/javascript; charset=utf-8"));
  s.Get("/api/state", [this](const httplib::Request&, httplib::Response& res) { res.set_content(feed_.snapshot_json(), "application/json"); });
  s.Get("/api/events", [this](const httplib::Request&, httplib::Response& res) {
    if (streams_.fetch_add(1) >= options_.max_streams) {
      streams_.fetch_sub(1);
      reply_json(res, 503, {{"error", "too many live streams open (" + std::to_string(options_.max_streams) + ")"}});
      return;
    }
    auto cursor = std::make_shared<LiveFeed::Cursor>();
    res.set_header("X-Accel-Buffering", "no");
    res.set_chunked_content_provider(
        "text/event-stream",
        [this, cursor](std::size_t, httplib::DataSink& sink) {
          // Blocks this connection's thread until there is news; a comment line every second lets a closed
          // browser be noticed (the write fails) even while the sim clock is paused.
          const auto message = feed_.next_message(*cursor, std::chrono::milliseconds(1000));
          if (feed_.closed()) return false;
          const std::string out = message ? *message : std::string(": idle\n\n");
          return sink.write(out.data(), out.size());
        },
        [this](bool) { streams_.fetch_sub(1); });
  });
  s.Post("/api/command", [this](const httplib::Request& req, httplib::Response& res) {
    const std::string auth = req.get_header_value("Authorization");
    const std::string prefix = "Bearer ";
    if (auth.empty()) return reply_json(res, 403, {{"error", "no operator token: open the address the console printed (it ends in #token=...)"}});
    if (auth.rfind(prefix, 0) != 0 || !same_token(auth.substr(prefix.size()), options_.token))
      return reply_json(res, 403, {{"error", "wrong operator token"}});
    nlohmann::json request;
    try {
      request = nlohmann::json::parse(req.body);
    } catch (const nlohmann::json::exception&) {
      return reply_json(res, 400, {{"error", "the body is not JSON"}});
    }
    const auto reply = on_command_(request);
    reply_json(res, reply.status, reply.body);
  });
}

}  // namespace gnc::services
