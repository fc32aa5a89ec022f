#include "console_service.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <ctime>
#include <filesystem>
#include <fstream>
#include <random>

#include "bus/convert.hpp"
#include "console/command_request.hpp"
#include "ground_format/format.hpp"
#include "console_restore.hpp"
#include "runtime/service_options.hpp"

namespace gnc::services {
namespace {

double seconds_since(std::chrono::steady_clock::time_point origin) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - origin).count();
}

// 128 bits from the kernel's generator (std::random_device reads /dev/urandom or getrandom on Linux).
std::string new_token() {
  std::random_device random;
  std::string out;
  for (int i = 0; i < 8; ++i) {
    char buf[8];
    std::snprintf(buf, sizeof buf, "%04x", static_cast<unsigned>(random() & 0xffffu));
    out += buf;
  }
  return out;
}

// HOST:PORT, [V6]:PORT, or auto (127.0.0.1, port 8000 + domain: each domain's console has its own port).
HttpOptions listen_address(const std::string& listen, int domain_id) {
  HttpOptions o;
  if (listen == "auto") {
    o.port = 8000 + domain_id;
    return o;
  }
  const auto colon = listen.rfind(':');
  if (colon == std::string::npos || colon == 0) throw runtime::StartupError("--listen: expected HOST:PORT or auto, not '" + listen + "'");
  o.host = listen.substr(0, colon);
  if (o.host.size() > 2 && o.host.front() == '[' && o.host.back() == ']') o.host = o.host.substr(1, o.host.size() - 2);
  try {
    std::size_t used = 0;
    o.port = std::stoi(listen.substr(colon + 1), &used);
    if (used != listen.size() - colon - 1 || o.port < 0 || o.port > 65535) throw std::out_of_range("port");
  } catch (const std::exception&) {
    throw runtime::StartupError("--listen: the port of '" + listen + "' is not within 0-65535");
  }
  return o;
}

void write_private_file(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0600);
  if (fd < 0) throw std::runtime_error("cannot write " + tmp);
  const bool ok = ::write(fd, text.data(), text.size()) == static_cast<ssize_t>(text.size());
  ::close(fd);
  if (!ok || std::rename(tmp.c_str(), path.c_str()) != 0) throw std::runtime_error("cannot write " + path);
}

// The token of an earlier console of this run (its console.url), so that a console restarted by the launcher does
// not lock out the operator's open page; a fresh one otherwise.
std::string token_for(const std::string& url_file) {
  std::ifstream in(url_file);
  std::string url;
  std::getline(in, url);
  const auto at = url.find("#token=");
  if (at != std::string::npos) {
    const std::string token = url.substr(at + 7);
    if (token.size() == 32 && token.find_first_not_of("0123456789abcdef") == std::string::npos) return token;
  }
  return new_token();
}

}  // namespace

ConsoleService::ConsoleService(runtime::ServiceRuntime& rt, const config::IssConfig& config, ConsoleOptions options,
                               bus::Bus* operator_bus, std::string why_not)
    : rt_(rt), options_(std::move(options)), model_(config.thermal), feed_(20000), token_(options_.url_file.empty() ? new_token() : token_for(options_.url_file)), why_not_(why_not) {
  model_.set_commanding(operator_bus != nullptr, why_not);
  if (!options_.recording.empty() && std::filesystem::exists(options_.recording)) {
    try {
      const auto n = restore_from_recording(model_, options_.recording);
      rt_.log().info("view started from " + options_.recording + ": " + std::to_string(n.commands) + " commands, " +
                     std::to_string(n.acks) + " acks, " + std::to_string(n.alarms) + " alarm states, " + std::to_string(n.plans) +
                     " plans, " + std::to_string(n.statuses) + " thermal statuses");
    } catch (const std::exception& e) {
      rt_.log().warn("view not started from " + options_.recording + ": " + e.what());
    }
  }
  if (operator_bus) command_writer_ = std::make_unique<bus::Writer<gnc::GroundCommand, gnc::GroundCommandPubSubType>>(*operator_bus, bus::kGroundCommand);
  const auto wall = [this] { return seconds_since(started_); };
  const auto keep = [this](auto reader) { readers_.push_back(std::shared_ptr<void>(std::move(reader))); };
  // The newest sample is all a display needs of these per-tick streams...
  keep(rt_.latest_reader<gnc::EphemerisState, gnc::EphemerisStatePubSubType>(
      bus::kEphemerisState, [this, wall](const gnc::EphemerisState& s) {
        model_.on_ephemeris(s, wall());
        rt_.set_sim_time(s.header().stamp().t_s());
      }));
  keep(rt_.latest_reader<gnc::AttitudeState, gnc::AttitudeStatePubSubType>(bus::kAttitudeState,
                                                                             [this](const gnc::AttitudeState& s) { model_.on_attitude(s); }));
  keep(rt_.latest_reader<gnc::AttitudeCommand, gnc::AttitudeCommandPubSubType>(
      bus::kAttitudeCommand, [this](const gnc::AttitudeCommand& c) { model_.on_attitude_command(c); }));
  // ...but every thermal status goes into the chart bins, so that decimation cannot skip the worst of them.
  keep(rt_.reader<gnc::ThermalStatus, gnc::ThermalStatusPubSubType>(bus::kThermalStatus,
                                                                     [this, wall](const gnc::ThermalStatus& s) { model_.on_thermal(s, wall()); }));
  keep(rt_.reader<gnc::SsvAlarm, gnc::SsvAlarmPubSubType>(bus::kThermalAlarm, [this](const gnc::SsvAlarm& a) { model_.on_alarm(a); }));
  keep(rt_.reader<gnc::ManeuverPlan, gnc::ManeuverPlanPubSubType>(bus::kPlanManeuver, [this](const gnc::ManeuverPlan& p) { model_.on_plan(p); }));
  keep(rt_.reader<gnc::CommandAck, gnc::CommandAckPubSubType>(bus::kGroundAck, [this](const gnc::CommandAck& a) { model_.on_ack(a); }));
  // Commands as they were on the bus, with the participant that authenticated as their sender.
  keep(rt_.unjudged_reader<gnc::GroundCommand, gnc::GroundCommandPubSubType>(
      bus::kGroundCommand,
      [this](const gnc::GroundCommand& c, const bus::fdds::SampleInfo& info) {
        const auto* auth = rt_.bus().peer_authentication();
        const auto now_ns = std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch());
        model_.on_command(c, auth ? auth->name_of(info.sample_identity.writer_guid().guidPrefix) : std::string(),
                          ground::iso_utc(now_ns.count()));
      },
      [](const bus::fdds::SampleInfo&) {}));
  keep(rt_.unjudged_reader<gnc::ServiceHealth, gnc::ServiceHealthPubSubType>(
      bus::kSystemHealth,
      [this, wall](const gnc::ServiceHealth& h, const bus::fdds::SampleInfo& info) {
        model_.on_health(h, bus::handle_key(info.publication_handle), wall());
      },
      [](const bus::fdds::SampleInfo&) {}, 0,
      [this](const bus::LivelinessChange& c) {
        if (c.alive_count_change < 0) model_.on_health_writer_lost(c.last_writer);
      }));

  auto http = listen_address(options_.listen, rt_.bus().domain_id());
  http.web_root = options_.web_root;
  http.chart_js = options_.chart_js;
  http.token = token_;
  http_ = std::make_unique<ConsoleHttp>(http, feed_, [this](const nlohmann::json& r) { return command(r); });
  if (!options_.url_file.empty()) write_private_file(options_.url_file, http_->url() + "#token=" + token_ + "\n");
  rt_.log().info("console at " + http_->url() + (command_writer_ ? "; operator address (with its token) in " +
                                                     (options_.url_file.empty() ? std::string("no file (--url-file)") : options_.url_file)
                                                 : "; view only: " + why_not));
}

ConsoleService::~ConsoleService() {
  if (http_) http_->stop();
}

CommandReply ConsoleService::command(const nlohmann::json& request) {
  if (!command_writer_) return {503, {{"error", "the console runs view only: " + why_not_}}};
  std::lock_guard lock(command_mutex_);
  const auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::system_clock::now().time_since_epoch()).count();
  const std::string id = "console-" + std::to_string(::getpid()) + "-" + std::to_string(ms % 100000000) + "-" + std::to_string(command_seq_ + 1);
  gnc::GroundCommand c;
  try {
    c = console::command_from_request(request, id);
  } catch (const console::CommandRequestError& e) {
    return {400, {{"error", e.what()}}};
  }
  if (command_writer_->matched() == 0) return {503, {{"error", "no service reads ground/command (is the graph running?)"}}};
  c.header(bus::make_header("gnc-console", ++command_seq_, 0.0, 0));
  if (!command_writer_->write(c)) return {503, {{"error", "the command could not be written (bus busy or shutting down)"}}};
  rt_.log().info("command " + id + " sent for the page: " + request.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace));
  return {202, {{"command_id", id}}};
}

void ConsoleService::publish() {
  const double wall = seconds_since(started_);
  model_.tick(wall);
  LiveFeed::Publication p;
  p.state = model_.state(wall).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  const auto& series = model_.series();
  if (series.generation() != series_generation_) {
    series_generation_ = series.generation();
    series_next_ = 0;
  }
  for (const auto& point : series.since(series_next_)) p.new_points.push_back(console::ConsoleModel::to_json(point).dump());
  series_next_ = series.end_index();
  p.series_generation = series_generation_;
  if (model_.predicted_version() != predicted_sent_) {
    predicted_sent_ = model_.predicted_version();
    p.predicted = model_.predicted().dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  }
  feed_.publish(std::move(p));
}

std::string ConsoleService::detail() const {
  return http_ ? http_->url() + (command_writer_ ? " (commanding)" : " (view only)") : std::string("starting");
}

int ConsoleService::run() {
  runtime::ServiceRuntime::Loop loop;
  loop.after_events = [this] {
    const auto now = std::chrono::steady_clock::now();
    if (now - last_publish_ < options_.update_period) return;
    last_publish_ = now;
    publish();
  };
  loop.wait = [] { return std::chrono::milliseconds(50); };
  loop.detail = [this] { return detail(); };
  const int code = rt_.run(loop);
  http_->stop();
  return code;
}

}  // namespace gnc::services
