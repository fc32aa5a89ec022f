// gnc-ground: the operator's tool on the GN&C bus (docs/design.md §11, contract). Sends ground/command and follows
// its ground/ack lifecycle; watches alarms, thermal status, plans and service health.
// Exit codes: 0 success (COMPLETED, or ACCEPTED without --wait), 1 REJECTED/FAILED/ABORTED, 2 bad usage,
// 3 timeout or nobody heard on the domain, 4 COMPLETED with actual (measured CRITICAL) SSV alarms during the maneuver.
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <map>
#include <optional>
#include <set>

#include <CLI/CLI.hpp>

#include "cli/subcommand_hint.hpp"

#include "bus/bus.hpp"
#include "runtime/service_options.hpp"
#include "runtime/shutdown.hpp"
#include "echo.hpp"
#include "history.hpp"
#include "topics.hpp"
#include "ground_format/format.hpp"
#include "ground_client.hpp"
#include "rendezvous_command.hpp"

namespace {

using namespace gnc;
using clock_type = std::chrono::steady_clock;

struct Common {
  int domain = 0;
  bool json = false;
  double timeout_s = 300.0;
  // No ack at all this long after a write: write the same command again. A reader that matched the command writer
  // after the write (a lossy link, a service restarted meanwhile) never gets a volatile sample that was written
  // before; the same id makes a second copy harmless. 0: never.
  double resend_s = 3.0;
  int max_resends = 5;
  std::string profiles;
  bus::BusSecurity security;  // identity empty: ground-operator to command, viewer to watch
};

// Commands go out as ground-operator (the identity permitted to publish ground/command); watching needs only viewer.
bus::BusSecurity security_as(const Common& c, const std::string& default_identity) {
  bus::BusSecurity s = c.security;
  if (s.identity.empty()) s.identity = default_identity;
  return s;
}

void print(const Common& c, const nlohmann::json& j, const std::string& text) {
  // Strings are escaped where they are read (ground::text); replacing what is left is the last line of defence.
  std::cout << (c.json ? j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) : text) << std::endl;
}

constexpr int kExitCompletedWithAlarms = 4;

// Sends one command and follows its acks until the first decision (or a terminal state with --wait). A maneuver
// waited for also follows thermal/alarm: the measured CRITICAL alarms raised during it decide exit code 4.
int run_command(const Common& c, gnc::GroundCommand cmd, bool wait) {
  bus::Bus bus({c.domain, c.profiles, "gnc-ground", security_as(c, "ground-operator")});
  const std::string id = cmd.command_id().to_string();
  std::optional<int> result;
  std::set<std::string> seen;
  std::string last_reason;
  ground::Handlers h;
  bool acked = false;
  h.ack = [&](const gnc::CommandAck& a) {
    if (a.command_id().to_string() != id) return;
    acked = true;
    const std::string key = std::string(ground::ack_state_name(a.state())) + "/" + a.header().source().to_string();
    if (!seen.insert(key).second) return;
    print(c, ground::to_json(a), ground::line(a));
    const auto s = a.state();
    if (s == gnc::ACK_REJECTED || s == gnc::ACK_FAILED || s == gnc::ACK_ABORTED) {
      result = 1;
      last_reason = ground::text(a.reason());
    } else if (s == gnc::ACK_COMPLETED) {
      result = 0;
    } else if (!wait && (s == gnc::ACK_ACCEPTED || s == gnc::ACK_PLANNING || s == gnc::ACK_PLAN_READY || s == gnc::ACK_EXECUTING)) {
      result = 0;
    }
  };
  std::set<std::string> actual_alarms;
  // Progress of the maneuver waited for: a line at every tenth of its duration, from its plan and the flown state.
  std::optional<gnc::ManeuverPlan> plan;
  int printed_tenths = 0;
  std::optional<double> propellant_at_start_kg;
  if (wait && cmd.kind() == gnc::GROUND_MANEUVER) {
    h.alarm = [&](const gnc::SsvAlarm& a) {
      if (a.predicted() || a.severity() != gnc::ALARM_CRITICAL || a.maneuver_id().to_string() != id) return;
      if (actual_alarms.insert(a.alarm_id().to_string()).second) print(c, ground::to_json(a), ground::line(a));
    };
    h.plan = [&](const gnc::ManeuverPlan& p) {
      if (p.plan_id().to_string() == id) plan = p;
    };
    h.attitude = [&](const gnc::AttitudeState& s) {
      if (s.command_id().to_string() != id) return;
      if (!propellant_at_start_kg) propellant_at_start_kg = s.propellant_kg();
      if (!plan || !(plan->duration_s() > 0.0)) return;
      const double fraction = (s.header().stamp().t_s() - plan->start_t_s()) / plan->duration_s();
      const int tenths = static_cast<int>(std::floor(fraction * 10.0 + 1e-9));
      if (tenths <= printed_tenths || tenths >= 10 || fraction < 0.0) return;
      printed_tenths = tenths;
      print(c, ground::progress_json(s, *plan, *propellant_at_start_kg), ground::progress_line(s, *plan, *propellant_at_start_kg));
    };
  }
  ground::GroundClient client(bus, h, true);
  if (!client.send(cmd, std::chrono::seconds(10))) {
    std::cerr << "gnc-ground: no service is listening on ground/command (domain " << c.domain << ")\n";
    return 3;
  }
  const auto seconds = [](double s) { return std::chrono::duration_cast<clock_type::duration>(std::chrono::duration<double>(s)); };
  const auto deadline = clock_type::now() + seconds(c.timeout_s);
  auto written_at = clock_type::now();
  int resends = 0;
  while (!result && !runtime::shutdown_requested() && clock_type::now() < deadline) {
    client.pump(std::chrono::milliseconds(50));
    if (!acked && c.resend_s > 0.0 && resends < c.max_resends && clock_type::now() - written_at >= seconds(c.resend_s)) {
      ++resends;
      std::cerr << "gnc-ground: no ack for " << id << " " << c.resend_s << " s after writing it: resent (" << resends << " of "
                << c.max_resends << ")" << std::endl;
      client.resend(cmd);
      written_at = clock_type::now();
    }
  }
  if (!result) {
    std::cerr << "gnc-ground: timeout after " << c.timeout_s << " s waiting for " << (wait ? "completion" : "acceptance") << " of " << id << '\n';
    return 3;
  }
  if (*result != 0 && !c.json) std::cerr << "gnc-ground: " << id << " failed: " << last_reason << '\n';
  if (*result == 0 && wait && cmd.kind() == gnc::GROUND_MANEUVER) {
    // Alarms and acks come from different writers: take the alarms already on their way.
    const auto settle = clock_type::now() + std::chrono::milliseconds(500);
    while (clock_type::now() < settle) client.pump(std::chrono::milliseconds(50));
    if (!actual_alarms.empty()) {
      std::cerr << "gnc-ground: " << id << " completed with " << actual_alarms.size() << " actual SSV alarm(s)\n";
      return kExitCompletedWithAlarms;
    }
  }
  return *result;
}

gnc::GroundCommand base_command(gnc::GroundCommandKind kind, const std::string& id, const std::string& prefix) {
  gnc::GroundCommand cmd;
  cmd.kind(kind);
  const std::string final_id = id.empty() ? ground::GroundClient::new_command_id(prefix) : id;
  if (final_id.size() > 48) throw std::length_error("command id longer than 48 characters");
  cmd.command_id(final_id);
  cmd.duration_min(0.0);
  cmd.time_scale(0.0);
  cmd.ack_all(false);
  cmd.accept_ssv(false);
  return cmd;
}

void set_text(gnc::GroundCommand& cmd, void (gnc::GroundCommand::*setter)(const eprosima::fastrtps::fixed_string<64>&),
              const std::string& value, const char* name) {
  if (value.size() > 64) throw std::length_error(std::string(name) + " longer than 64 characters");
  (cmd.*setter)(value);
}

// A service publishes system/health once a wall second: this long without a sample means nobody is there.
constexpr std::chrono::seconds kNobodyHeardAfter{5};

struct WatchOptions {
  bool alarms = false, status = false, attitude = false, health = false, liveliness = false;
  double duration_s = 0.0;
  double every_s = 60.0;  // sim seconds between status/attitude lines
};

// The first 'every' mark of sim time after t: lines fall on the grid of marks (0, every, 2 every, ...), so a sample
// the watch missed moves one line, not every line after it. every <= 0 prints every sample.
double next_mark(double t_s, double every_s) {
  if (!(every_s > 0.0)) return t_s;
  return (std::floor(t_s / every_s + 1e-9) + 1.0) * every_s;
}

int run_watch(const Common& c, const WatchOptions& w) {
  bus::Bus bus({c.domain, c.profiles, "gnc-ground-watch", security_as(c, "viewer")});
  const bool all = !w.alarms && !w.status && !w.attitude && !w.health && !w.liveliness;
  double next_status_t = -1e300, next_att_t = -1e300;
  std::map<std::string, std::string> last_alarm_state;
  ground::Handlers h;
  h.ack = [&](const gnc::CommandAck& a) { if (all) print(c, ground::to_json(a), ground::line(a)); };
  h.alarm = [&](const gnc::SsvAlarm& a) {
    const std::string key = a.alarm_id().to_string();
    const std::string state = ground::alarm_state_name(a.state());
    if (last_alarm_state[key] == state) return;
    last_alarm_state[key] = state;
    if (all || w.alarms) print(c, ground::to_json(a), ground::line(a));
  };
  // A gap is thermal/status going silent while the clock still runs (attitude/state keeps coming): a slow
  // console reader may drop single volatile samples, so counting missing ticks would cry wolf.
  auto last_status_wall = clock_type::now();
  auto last_attitude_wall = clock_type::time_point{};
  double last_status_t = 0.0;
  bool status_seen = false, gap_open = false;
  h.status = [&](const gnc::ThermalStatus& s) {
    const double t = s.header().stamp().t_s();
    if (gap_open) {
      gap_open = false;
      nlohmann::json j{{"event", "resumed"}, {"topic", "thermal/status"}, {"t_s", t}, {"gap_sim_s", t - last_status_t}};
      print(c, j, ground::stamp(t) + " RESUMED thermal/status after a gap of " + std::to_string(static_cast<int>(t - last_status_t)) +
                      " sim s (no SSV monitoring from t=" + std::to_string(static_cast<int>(last_status_t)) + " s)");
    }
    status_seen = true;
    last_status_wall = clock_type::now();
    last_status_t = t;
    if ((all || w.status) && t >= next_status_t) {
      next_status_t = next_mark(t, w.every_s);
      print(c, ground::to_json(s), ground::line(s));
    }
  };
  h.attitude = [&](const gnc::AttitudeState& s) {
      last_attitude_wall = clock_type::now();
      if (!(all || w.attitude) || s.header().stamp().t_s() < next_att_t) return;
      next_att_t = next_mark(s.header().stamp().t_s(), w.every_s);
      print(c, ground::to_json(s), ground::line(s));
    };
  h.plan = [&](const gnc::ManeuverPlan& p) { if (all) print(c, ground::to_json(p, false), ground::line(p)); };
  if (all || w.health) h.health = [&](const gnc::ServiceHealth&) {};
  h.liveliness = [&](const std::string& service, bool alive, std::uint32_t pid) {
    nlohmann::json j{{"event", "liveliness"}, {"service", service}, {"alive", alive}};
    if (pid != 0) j["pid"] = pid;
    print(c, j, std::string("[wall        ] ") + (alive ? "UP     " : "LOST   ") + service + (alive ? " is alive" : " stopped answering (liveliness lost)"));
  };
  if (w.liveliness) {  // a supervisor's view: system/health only, no per-tick streams
    h.ack = {};
    h.alarm = {};
    h.status = {};
    h.attitude = {};
    h.plan = {};
  }
  // Heard: any sample at all. A watch on a domain where nobody talks says so instead of printing nothing.
  bool heard = false;
  const auto heard_too = [&heard](auto& handler) {
    if (!handler) return;
    handler = [&heard, inner = handler](const auto& sample) {
      heard = true;
      inner(sample);
    };
  };
  heard_too(h.ack);
  heard_too(h.alarm);
  heard_too(h.status);
  heard_too(h.attitude);
  heard_too(h.plan);
  if (!h.health) h.health = [](const gnc::ServiceHealth&) {};
  heard_too(h.health);
  ground::GroundClient client(bus, h);
  const auto start = clock_type::now();
  bool told_silence = false;
  while (!runtime::shutdown_requested()) {
    client.pump(std::chrono::milliseconds(50));
    if (!heard && !told_silence && clock_type::now() - start > kNobodyHeardAfter) {
      told_silence = true;
      std::cerr << "gnc-ground: nothing heard on domain " << c.domain << " after " << kNobodyHeardAfter.count()
                << " s: no GN&C service is running there (or none this identity may read); still listening\n";
    }
    const auto now = clock_type::now();
    if (status_seen && !gap_open && now - last_status_wall > std::chrono::milliseconds(1500) &&
        now - last_attitude_wall < std::chrono::milliseconds(1000)) {
      gap_open = true;
      nlohmann::json j{{"event", "gap"}, {"topic", "thermal/status"}, {"last_t_s", last_status_t}};
      print(c, j, ground::stamp(last_status_t) + " GAP    thermal/status silent while the clock runs (last status at this time)");
    }
    if (w.duration_s > 0 && clock_type::now() - start > std::chrono::duration<double>(w.duration_s)) break;
  }
  if (!heard) {
    std::cerr << "gnc-ground: nothing was heard on domain " << c.domain << '\n';
    return 3;
  }
  return 0;
}

// Lists the durable plan or alarm topic. "No alarms" is only said once the service that owns the topic has been
// heard (its health): on a domain where it does not run, nothing is known, and that is exit 3.
int run_listing(const Common& c, bool plans, double listen_s) {
  bus::Bus bus({c.domain, c.profiles, "gnc-ground-list", security_as(c, "viewer")});
  std::map<std::string, gnc::SsvAlarm> alarms;
  std::map<std::string, gnc::ManeuverPlan> plan_list;
  const std::string owner = plans ? "gnc-attitude-planner" : "gnc-thermal-monitor";
  bool owner_heard = false;
  ground::Handlers h;
  if (plans) h.plan = [&](const gnc::ManeuverPlan& p) { plan_list[p.plan_id().to_string()] = p; };
  else h.alarm = [&](const gnc::SsvAlarm& a) { alarms[a.alarm_id().to_string()] = a; };
  h.health = [&](const gnc::ServiceHealth& health) { owner_heard = owner_heard || ground::text(health.service()) == owner; };
  ground::GroundClient client(bus, h);
  const auto start = clock_type::now();
  const auto listen = std::chrono::duration_cast<clock_type::duration>(std::chrono::duration<double>(listen_s));
  // Past --listen-s, wait a little more for the owner's health only (discovery with authentication takes seconds).
  while (!runtime::shutdown_requested()) {
    const auto waited = clock_type::now() - start;
    if (waited >= listen && (owner_heard || waited >= listen + kNobodyHeardAfter)) break;
    client.pump(std::chrono::milliseconds(50));
  }
  for (const auto& [id, p] : plan_list) print(c, ground::to_json(p, false), ground::line(p));
  for (const auto& [id, a] : alarms) print(c, ground::to_json(a), ground::line(a));
  if (!owner_heard && plan_list.empty() && alarms.empty()) {
    std::cerr << "gnc-ground: " << owner << " not heard on domain " << c.domain << ": " << (plans ? "plans" : "alarms")
              << " unknown\n";
    return 3;
  }
  if (!c.json && plan_list.empty() && alarms.empty()) std::cout << (plans ? "no plan published" : "no alarms") << '\n';
  return 0;
}

// The values the subcommands fill, and which subcommand was given.
struct CommandArgs {
  std::string id, to, from, algorithm = "eigenaxis", start = "now", attitude, alarm_id;
  double duration_min = 93.0, scale = 0.0;
  bool wait = false, ack_all = false, accept_ssv = false;
};

struct ViewArgs {
  WatchOptions watch;
  double listen_s = 2.0;
  ground::EchoOptions echo;
  ground::TopicsOptions topics;
  ground::HistoryOptions history;
  ground::RendezvousOptions rendezvous;
};

struct Subcommands {
  CLI::App *maneuver = nullptr, *hold = nullptr, *abort = nullptr, *ack = nullptr, *time_scale = nullptr;
  CLI::App *watch = nullptr, *plans = nullptr, *alarms = nullptr, *echo = nullptr, *topics = nullptr, *history = nullptr,
           *rendezvous = nullptr;
  bool waits_for_no_ack() const { return *watch || *plans || *alarms || *echo || *history || *topics; }
};

// The common options are accepted after the subcommand name as well; --timeout-s only where acks are waited for.
void add_common(CLI::App* sub, Common& c) {
  sub->add_option("--domain", c.domain, "DDS domain id")->check(CLI::Range(0, 200));
  sub->add_flag("--json", c.json, "One JSON object per line");
}

void add_timeout(CLI::App* sub, Common& c) {
  sub->add_option("--timeout-s", c.timeout_s, "Wall-clock limit for waiting on acks")->check(CLI::Range(0.1, 86400.0))->capture_default_str();
}

// Only where gnc-ground itself writes a ground/command and follows its acks (not rendezvous: its request is answered
// on its own topic).
void add_resend(CLI::App* sub, Common& c) {
  sub->add_option("--resend-s", c.resend_s, "Write the command again (same id) when no ack came this long after (0: never)")
      ->check(CLI::Range(0.0, 3600.0))->capture_default_str();
  sub->add_option("--max-resends", c.max_resends, "At most this many copies")->check(CLI::Range(0, 100))->capture_default_str();
}

// CLI11 would read '' as 0 (lockstep): a time scale must be written out, finite, and one the clock takes.
std::string check_time_scale(const std::string& text) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(v)) return "time scale '" + text + "' is not a finite number";
  if (!(v == 0.0 || (v >= 0.01 && v <= 10000.0))) return "time scale must be 0 (lockstep) or within [0.01, 10000]";
  return "";
}

void add_command_subcommands(CLI::App& app, Common& c, CommandArgs& a, Subcommands& s) {
  s.maneuver = app.add_subcommand("maneuver", "Plan and fly a maneuver");
  add_common(s.maneuver, c);
  s.maneuver->add_option("--to", a.to, "Target attitude: +XVV, -XVV or ypr:Y,P,R")->required();
  s.maneuver->add_option("--from", a.from, "Initial attitude (default: the current one)");
  s.maneuver->add_option("--algorithm", a.algorithm, "eigenaxis | opm | tcopm")->capture_default_str();
  s.maneuver->add_option("--duration-min", a.duration_min, "Maneuver duration, minutes")->capture_default_str();
  s.maneuver->add_option("--start", a.start, "now | orbit-noon | t=S (sim seconds)")->capture_default_str();
  s.maneuver->add_flag("--wait", a.wait,
                       "Wait for COMPLETED (exit 0; 4 if actual SSV alarms were raised during it) or REJECTED/FAILED/ABORTED "
                       "(exit 1), with a progress line every tenth of the maneuver");
  s.maneuver->add_flag("--accept-ssv", a.accept_ssv, "Fly the plan even if its screening predicts an SSV (otherwise REJECTED)");
  add_timeout(s.maneuver, c);
  add_resend(s.maneuver, c);
  s.maneuver->add_option("--id", a.id, "Command id (default: generated)");

  s.hold = app.add_subcommand("hold", "Hold an LVLH attitude (default: the current one)");
  add_common(s.hold, c);
  s.hold->add_option("--attitude", a.attitude, "+XVV, -XVV or ypr:Y,P,R");
  s.hold->add_flag("--wait", a.wait, "Wait for COMPLETED");
  s.hold->add_option("--id", a.id, "Command id");
  add_timeout(s.hold, c);
  add_resend(s.hold, c);

  s.abort = app.add_subcommand("abort", "Abort the maneuver in progress (the planner holds the current attitude)");
  add_common(s.abort, c);
  s.abort->add_flag("--wait", a.wait, "Wait for COMPLETED");
  s.abort->add_option("--id", a.id, "Command id");
  add_timeout(s.abort, c);
  add_resend(s.abort, c);

  s.ack = app.add_subcommand("ack", "Acknowledge an SSV alarm");
  add_common(s.ack, c);
  s.ack->add_option("alarm_id", a.alarm_id, "Alarm id (see `alarms`)");
  s.ack->add_flag("--all", a.ack_all, "Acknowledge every alarm");
  s.ack->add_option("--id", a.id, "Command id");
  add_timeout(s.ack, c);
  add_resend(s.ack, c);

  s.time_scale = app.add_subcommand("time-scale", "Set the simulation time scale (0 = lockstep)");
  add_common(s.time_scale, c);
  s.time_scale->add_option("scale", a.scale, "0 = lockstep, 1 = real time, S = accelerated (0 or within [0.01, 10000])")
      ->required()
      ->check(check_time_scale);
  s.time_scale->add_option("--id", a.id, "Command id");
  add_timeout(s.time_scale, c);
  add_resend(s.time_scale, c);
}

void add_view_subcommands(CLI::App& app, Common& c, ViewArgs& v, Subcommands& s) {
  s.watch = app.add_subcommand("watch", "Live events: acks, alarms, plans, status, service liveliness");
  add_common(s.watch, c);
  auto& w = v.watch;
  s.watch->add_flag("--alarms", w.alarms, "Only alarms (and liveliness)");
  s.watch->add_flag("--liveliness", w.liveliness, "Only service liveliness (system/health alone: light enough for a supervisor)");
  s.watch->add_flag("--status", w.status, "Thermal status lines (every --every-s of sim time)");
  s.watch->add_flag("--attitude", w.attitude, "Attitude lines (every --every-s of sim time)");
  s.watch->add_option("--every-s", w.every_s, "Sim seconds between status/attitude lines (each the first sample at or after a multiple of it)")
      ->check(CLI::Range(0.0, 1e6))
      ->capture_default_str();
  s.watch->add_option("--duration-s", w.duration_s, "Stop after this many wall seconds (0: until Ctrl-C)")->check(CLI::Range(0.0, 1e6));

  s.plans = app.add_subcommand("plans", "List the published plan (durable topic)");
  add_common(s.plans, c);
  s.plans->add_option("--listen-s", v.listen_s, "Discovery time to wait")->check(CLI::Range(0.1, 60.0));
  s.alarms = app.add_subcommand("alarms", "List known SSV alarms and their states (durable topic)");
  add_common(s.alarms, c);
  s.alarms->add_option("--listen-s", v.listen_s, "Discovery time to wait")->check(CLI::Range(0.1, 60.0));

  s.echo = app.add_subcommand("echo", "Print a topic's samples as they arrive (one JSON object per line)");
  add_common(s.echo, c);
  s.echo->add_option("topic", v.echo.topic, "Topic name, e.g. attitude/state")->required();
  s.echo->add_option("--count", v.echo.count, "Stop after N samples")->check(CLI::Range(0L, 1000000000L));
  s.echo->add_option("--duration-s", v.echo.duration_s, "Stop after this many wall seconds")->check(CLI::Range(0.0, 1e6));
  s.topics = app.add_subcommand("topics", "Every topic now: type, writers and their participants, samples per second");
  add_common(s.topics, c);
  s.topics->add_option("--listen-s", v.topics.listen_s, "Wall seconds to listen")->check(CLI::Range(0.5, 600.0))->capture_default_str();

  if (const char* state = std::getenv("GNC_STATE_DIR"); state && *state) v.history.recording = std::string(state) + "/recording.db3";
  s.history = app.add_subcommand("history", "Every ground command of a flight recording: who sent it, when, its whole ack lifecycle");
  s.history->add_option("--recording", v.history.recording, "Recording written by gnc-record (default: $GNC_STATE_DIR/recording.db3)")
      ->required(v.history.recording.empty());
  s.history->add_option("--id", v.history.command_id, "Only this command");
  s.history->add_flag("--json", c.json, "One JSON object per command");
  s.rendezvous = ground::add_rendezvous_subcommand(app, v.rendezvous);
  add_common(s.rendezvous, c);
  add_timeout(s.rendezvous, c);
}

// The given command subcommand, sent; nullopt when the subcommand is not one of them.
std::optional<int> run_command_subcommand(const Common& c, const CommandArgs& a, const Subcommands& s) {
  if (*s.maneuver) {
    auto cmd = base_command(gnc::GROUND_MANEUVER, a.id, "man");
    set_text(cmd, &gnc::GroundCommand::to_attitude, a.to, "--to");
    set_text(cmd, &gnc::GroundCommand::from_attitude, a.from, "--from");
    if (a.algorithm.size() > 16) throw std::length_error("--algorithm longer than 16 characters");
    cmd.algorithm(a.algorithm);
    if (a.start.size() > 32) throw std::length_error("--start longer than 32 characters");
    cmd.start(a.start);
    cmd.duration_min(a.duration_min);  // validated by the planner, which answers REJECTED with the reason
    cmd.accept_ssv(a.accept_ssv);
    return run_command(c, cmd, a.wait);
  }
  if (*s.hold) {
    auto cmd = base_command(gnc::GROUND_HOLD, a.id, "hold");
    set_text(cmd, &gnc::GroundCommand::to_attitude, a.attitude, "--attitude");
    return run_command(c, cmd, a.wait);
  }
  if (*s.abort) return run_command(c, base_command(gnc::GROUND_ABORT, a.id, "abort"), a.wait);
  if (*s.ack) {
    if (a.alarm_id.empty() == !a.ack_all) {
      std::cerr << "gnc-ground: error: give an ALARM_ID or --all\n";
      return 2;
    }
    auto cmd = base_command(gnc::GROUND_ACK_ALARM, a.id, "ack");
    set_text(cmd, &gnc::GroundCommand::alarm_id, a.alarm_id, "ALARM_ID");
    cmd.ack_all(a.ack_all);
    return run_command(c, cmd, true);
  }
  if (*s.time_scale) {
    auto cmd = base_command(gnc::GROUND_SET_TIME_SCALE, a.id, "ts");
    cmd.time_scale(a.scale);
    return run_command(c, cmd, true);
  }
  return std::nullopt;
}

// The bus settings of the common options, for a subcommand with options of its own.
template <typename Options>
Options& on_bus(Options& o, const Common& c, const std::string& default_identity) {
  o.domain = c.domain;
  o.profiles = c.profiles;
  o.security = security_as(c, default_identity);
  o.json = c.json;
  return o;
}

// The given viewing subcommand (or rendezvous, which has its own client); 2 when none was given.
int run_view_subcommand(const Common& c, ViewArgs& v, const Subcommands& s) {
  if (*s.watch) return run_watch(c, v.watch);
  if (*s.plans) return run_listing(c, true, v.listen_s);
  if (*s.alarms) return run_listing(c, false, v.listen_s);
  if (*s.echo) return ground::echo_topic(on_bus(v.echo, c, "viewer"));
  if (*s.topics) return ground::list_topics(on_bus(v.topics, c, "viewer"));
  if (*s.history) {
    v.history.json = c.json;
    return ground::print_history(v.history);
  }
  if (*s.rendezvous) {
    v.rendezvous.timeout_s = c.timeout_s;
    return ground::run_rendezvous(on_bus(v.rendezvous, c, "ground-operator"));
  }
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"gnc-ground: command the GN&C services and watch them (docs/design.md §11)", "gnc-ground"};
  app.require_subcommand(1);
  Common c;
  c.security.shared_memory = false;  // a short-lived participant: UDP only (bus/security.hpp says why)
  app.add_option("--domain", c.domain, "DDS domain id")->check(CLI::Range(0, 200))->capture_default_str();
  app.add_flag("--json", c.json, "One JSON object per line");
  // Before the subcommand too (gnc-ground --timeout-s 8 hold), but refused with a subcommand that waits for no ack.
  auto* top_timeout = app.add_option("--timeout-s", c.timeout_s,
                                     "Wall-clock limit for waiting on acks (maneuver, hold, abort, ack, time-scale, rendezvous)")
                          ->check(CLI::Range(0.1, 86400.0))
                          ->capture_default_str();
  app.add_option("--dds-profiles", c.profiles, "Fast DDS XML profiles");
  app.add_option("--identity", c.security.identity,
                 "DDS-Security identity in the PKI (default: ground-operator to command, viewer to watch and list)");
  runtime::add_security_options(app, c.security);
  CommandArgs command_args;
  ViewArgs view_args;
  Subcommands subs;
  add_command_subcommands(app, c, command_args, subs);
  add_view_subcommands(app, c, view_args, subs);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    const auto unknown = cli::unknown_subcommand(app, std::vector<std::string>(argv + 1, argv + argc));
    std::cerr << "gnc-ground: error: " << (unknown ? *unknown : std::string(e.what())) << " (see --help)\n";
    return 2;
  }
  if (top_timeout->count() > 0 && subs.waits_for_no_ack()) {
    std::cerr << "gnc-ground: error: --timeout-s limits the wait for acks; " << app.get_subcommands().front()->get_name()
              << " waits for none (watch and echo have --duration-s, plans and alarms --listen-s; topics --listen-s, history reads a file)\n";
    return 2;
  }
  runtime::install_shutdown_handlers();
  try {
    if (const auto code = run_command_subcommand(c, command_args, subs)) return *code;
    return run_view_subcommand(c, view_args, subs);
  } catch (const std::exception& e) {
    std::cerr << "gnc-ground: error: " << e.what() << '\n';
    return 2;
  }
}
