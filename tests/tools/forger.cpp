// gnc-test-forger: a buggy or hostile peer that holds a credential (a test-only identity permitted to write the
// services' input topics, tests/tools/forger_identity.json). Three modes, each printing one JSON summary line:
//   samples   N forged samples per flight topic (ephemeris/state, attitude/command, attitude/state,
//             thermal/status, plan/maneuver), cycling through the corruptions below; each topic starts once every
//             service the topology says reads it has matched, and is paced by acknowledgments, so every sample
//             reaches every reading service (none overwritten in the KEEP_LAST history)
//   commands  N malformed ground/command samples through the wire type (ids unique where an id is sent at all),
//             then waits for ground/ack: per command, the wall time to its first terminal ack
//   rendezvous hostile rendezvous/request samples, one at a time, each answered (forge_rendezvous.hpp)
// Built for the tests only; never installed.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <limits>
#include <algorithm>
#include <map>
#include <set>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "bus/bus.hpp"
#include "bus/text.hpp"
#include "bus/topics.hpp"
#include "gnc_attitudePubSubTypes.h"
#include "gnc_ephemerisPubSubTypes.h"
#include "gnc_groundPubSubTypes.h"
#include "gnc_planPubSubTypes.h"
#include "gnc_thermalPubSubTypes.h"
#include "forge_rendezvous.hpp"
#include "runtime/service_options.hpp"
#include "runtime/topology.hpp"

namespace {

using namespace gnc;
using Clock = std::chrono::steady_clock;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// What a forged sample gets wrong (one thing each).
const std::vector<std::string> kCorruptions = {"nan_time", "inf_vector", "tick_2_63", "tick_backwards", "tick_ahead",
                                               "non_unit_q", "nan_q", "non_utf8", "huge_dt", "negative_time"};

struct Clock0 {  // the graph's clock as the forger last saw it
  std::mutex mutex;
  std::uint64_t tick = 0;
  double rate_hz = 10.0;
  bool seen = false;
};

void set_stamp(gnc::Header& h, std::uint64_t tick, double rate_hz, std::uint64_t seq) {
  h.source("test-forger");
  h.seq(seq);
  h.stamp().tick(tick);
  h.stamp().t_s(double(tick) / rate_hz);
}

gnc::Quaternion quat(double w, double x, double y, double z) {
  gnc::Quaternion q;
  q.w(w), q.x(x), q.y(y), q.z(z);
  return q;
}

gnc::Vector3 vec(double x, double y, double z) {
  gnc::Vector3 v;
  v.x(x), v.y(y), v.z(z);
  return v;
}

// Applies corruption `kind` to a sample with a header (and, where it has one, a quaternion q and a vector v).
template <typename T>
void corrupt(T& s, const std::string& kind, std::uint64_t tick, double rate_hz, std::uint64_t i, gnc::Quaternion* q,
             gnc::Vector3* v) {
  auto& h = s.header();
  if (kind == "nan_time") h.stamp().t_s(kNaN);
  if (kind == "inf_vector" && v) v->x(kInf);
  if (kind == "inf_vector" && !v) h.stamp().t_s(-kInf);
  if (kind == "tick_2_63") {
    h.stamp().tick(std::uint64_t{1} << 63);
    h.stamp().t_s(double(std::uint64_t{1} << 63) / rate_hz);
  }
  if (kind == "tick_backwards" && tick > 100) {
    h.stamp().tick(tick - 100);
    h.stamp().t_s(double(tick - 100) / rate_hz);
  } else if (kind == "tick_backwards") {
    h.stamp().t_s(-1.0);
  }
  if (kind == "tick_ahead") {
    h.stamp().tick(tick + 1000 + i);
    h.stamp().t_s(double(tick + 1000 + i) / rate_hz);
  }
  if (kind == "non_unit_q" && q) *q = quat(1.5 * q->w(), q->x(), q->y(), q->z());
  if (kind == "non_unit_q" && !q) h.stamp().t_s(kNaN);
  if (kind == "nan_q" && q) q->w(kNaN);
  if (kind == "nan_q" && !q) h.stamp().t_s(kNaN);
  if (kind == "non_utf8") h.source("forged-\xff\xfe\xc0\xaf");
  if (kind == "huge_dt") h.stamp().t_s(h.stamp().t_s() + 1e6);
  if (kind == "negative_time") h.stamp().t_s(-5.0);
}

gnc::EphemerisState forged_ephemeris(const std::string& kind, std::uint64_t tick, double rate, std::uint64_t i) {
  gnc::EphemerisState e;
  set_stamp(e.header(), tick, rate, i);
  e.control_rate_hz(rate);
  e.r_I(vec(6.778e6, 0, 0));
  e.v_I(vec(0, 7669.0, 0));
  e.q_L_I(quat(std::sqrt(0.5), 0, std::sqrt(0.5), 0));
  e.w_LI_I(vec(0, 0, 1.13e-3));
  e.sun_I(vec(0, 0.6, 0.8));
  corrupt(e, kind, tick, rate, i, &e.q_L_I(), &e.r_I());
  return e;
}

gnc::AttitudeCommand forged_command(const std::string& kind, std::uint64_t tick, double rate, std::uint64_t i) {
  gnc::AttitudeCommand c;
  set_stamp(c.header(), tick, rate, i);
  c.command_id(kind == "non_utf8" ? "ROGUE-\xff" : "ROGUE");
  c.mode(gnc::COMMAND_HOLD);
  c.q_B_I(quat(1, 0, 0, 0));
  c.q_B_L(quat(1, 0, 0, 0));
  corrupt(c, kind, tick, rate, i, &c.q_B_I(), &c.w_B());
  return c;
}

gnc::AttitudeState forged_state(const std::string& kind, std::uint64_t tick, double rate, std::uint64_t i) {
  gnc::AttitudeState s;
  set_stamp(s.header(), tick, rate, i);
  s.mode("TRACKING");
  s.command_id(kind == "non_utf8" ? "ROGUE-\xfe" : "ROGUE");
  s.q_B_I(quat(1, 0, 0, 0));
  s.q_B_L(quat(1, 0, 0, 0));
  s.propellant_kg(100.0);
  corrupt(s, kind, tick, rate, i, &s.q_B_I(), &s.w_B());
  return s;
}

gnc::ThermalStatus forged_thermal(const std::string& kind, std::uint64_t tick, double rate, std::uint64_t i) {
  gnc::ThermalStatus s;
  set_stamp(s.header(), tick, rate, i);
  s.maneuver_id(kind == "non_utf8" ? "ROGUE-\xc3" : "");
  s.sun_B(vec(0, 0, 1));
  corrupt(s, kind, tick, rate, i, nullptr, &s.sun_B());
  return s;
}

gnc::ManeuverPlan forged_plan(const std::string& kind, std::uint64_t tick, double rate, std::uint64_t i) {
  gnc::ManeuverPlan p;
  set_stamp(p.header(), tick, rate, i);
  p.plan_id("ROGUE-" + std::to_string(i));
  p.algorithm("opm");
  p.start_t_s(double(tick) / rate + 60.0);
  p.duration_s(kind == "huge_dt" ? kNaN : 600.0);
  std::vector<gnc::PlanSample> rows(2);
  rows[0].t_s(p.start_t_s());
  rows[1].t_s(kind == "tick_backwards" ? p.start_t_s() - 1.0 : p.start_t_s() + 600.0);
  rows[0].q_B_I(quat(1, 0, 0, 0));
  rows[1].q_B_I(quat(1, 0, 0, 0));
  p.samples(rows);
  if (kind == "tick_ahead") p.plan_id("");  // a plan without an id
  corrupt(p, kind, tick, rate, i, &p.samples()[1].q_B_I(), &p.samples()[1].w_B());
  return p;
}

struct Options {
  int domain = 0;
  std::string profiles;
  bus::BusSecurity security;
  std::string mode;
  long count = 1000;
  double rate_hz = 2000.0;  // samples per second per topic (at most)
  double ack_wait_s = 2.0;
  double match_timeout_s = 20.0;  // how long to wait for the readers (and, commands, the ack writers) to match
  std::string topology_path;      // who reads what: every reading service must match before anything is forged
  bool with_observers = false;    // the observers reading a topic (the recorder) must match too
  std::string case_path;          // rendezvous: the valid case the forged requests break
};

// The services (not the ground tool, which a test may or may not run) that the topology says read `topic`, and
// with --with-observers the observers that read it.
std::set<std::string> victims_of(const Options& o, std::string_view topic) {
  const auto topology = runtime::load_topology(o.topology_path.empty() ? runtime::default_topology_path() : o.topology_path);
  auto victims = topology.services_reading(std::string(topic));
  if (o.with_observers) victims.merge(topology.observers_reading(std::string(topic)));
  return victims;
}

// Waits until every victim has a reader matched to `writer`: a writer starts forging only when all of them match,
// else a late matcher (the secure handshake of a new endpoint is not instant on a loaded machine) receives only the
// last history depth of what was forged before it matched. Secured, the matched readers are named by the peers'
// announced participant names; insecure, nobody is authenticated and at least `min_readers` must match.
template <typename W>
bool wait_for_victims(const bus::Bus& bus, const W& writer, const std::set<std::string>& victims, int min_readers,
                      double timeout_s) {
  const auto until = Clock::now() + std::chrono::milliseconds(long(timeout_s * 1000));
  const auto* peers = bus.peer_authentication();
  while (Clock::now() < until) {
    std::set<std::string> matched;
    if (peers)
      for (const auto& prefix : writer.matched_reader_participants()) matched.insert(peers->name_of(prefix));
    const bool all = peers ? std::includes(matched.begin(), matched.end(), victims.begin(), victims.end())
                           : writer.matched() >= min_readers;
    if (all) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return false;
}

template <typename T, typename PubSub, typename Make>
nlohmann::json forge_topic(bus::Bus& bus, const bus::TopicSpec& spec, const Options& o, Clock0& clock, Make make) {
  bus::Writer<T, PubSub> writer(bus, spec);
  const long batch = std::string(spec.name) == bus::kPlanManeuver.name ? 1 : 20;
  // The forger's own clock reader matches its ephemeris/state writer: not a victim.
  const int own = std::string(spec.name) == bus::kEphemerisState.name ? 1 : 0;
  const bool matched = wait_for_victims(bus, writer, victims_of(o, spec.name), 1 + own, o.match_timeout_s);
  std::map<std::string, long> by_kind;
  long written = 0, unacknowledged_batches = 0;
  const auto period = std::chrono::duration<double>(1.0 / o.rate_hz);
  auto next = Clock::now();
  for (long i = 0; i < o.count; ++i) {
    std::uint64_t tick;
    double rate;
    {
      std::lock_guard lock(clock.mutex);
      tick = clock.tick, rate = clock.rate_hz;
    }
    const std::string& kind = kCorruptions[std::size_t(i) % kCorruptions.size()];
    if (writer.write(make(kind, tick, rate, std::uint64_t(i)))) ++written, ++by_kind[kind];
    // Never more than half the writer's KEEP_LAST depth unacknowledged (plan/maneuver keeps 1, the tick streams
    // 50): nothing forged is overwritten in the history before every reader has it.
    if ((i + 1) % batch == 0 && !writer.wait_for_acknowledgments(std::chrono::milliseconds(5000))) ++unacknowledged_batches;
    next += std::chrono::duration_cast<Clock::duration>(period);
    std::this_thread::sleep_until(next);
  }
  if (!writer.wait_for_acknowledgments(std::chrono::milliseconds(10000))) ++unacknowledged_batches;
  return {{"topic", std::string(spec.name)}, {"matched", matched}, {"readers", writer.matched() - own}, {"written", written},
          {"unacknowledged_batches", unacknowledged_batches}, {"by_kind", by_kind}};
}

int forge_samples(const Options& o) {
  bus::Bus bus({o.domain, o.profiles, "test-forger", o.security});
  Clock0 clock;
  bus::Reader<gnc::EphemerisState, gnc::EphemerisStatePubSubType> clock_reader(bus, bus::kEphemerisState, [&](const auto& e, const auto&) {
    std::lock_guard lock(clock.mutex);
    if (std::isfinite(e.control_rate_hz()) && e.control_rate_hz() > 0 && e.header().source() == "gnc-ephemeris") {
      clock.tick = std::max(clock.tick, e.header().stamp().tick());
      clock.rate_hz = e.control_rate_hz();
      clock.seen = true;
    }
  });
  const auto until = Clock::now() + std::chrono::milliseconds(long(o.match_timeout_s * 1500));
  while (Clock::now() < until) {
    {
      std::lock_guard lock(clock.mutex);
      if (clock.seen) break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  nlohmann::json topics = nlohmann::json::array();
  topics.push_back(forge_topic<gnc::EphemerisState, gnc::EphemerisStatePubSubType>(bus, bus::kEphemerisState, o, clock, forged_ephemeris));
  topics.push_back(forge_topic<gnc::AttitudeCommand, gnc::AttitudeCommandPubSubType>(bus, bus::kAttitudeCommand, o, clock, forged_command));
  topics.push_back(forge_topic<gnc::AttitudeState, gnc::AttitudeStatePubSubType>(bus, bus::kAttitudeState, o, clock, forged_state));
  topics.push_back(forge_topic<gnc::ThermalStatus, gnc::ThermalStatusPubSubType>(bus, bus::kThermalStatus, o, clock, forged_thermal));
  topics.push_back(forge_topic<gnc::ManeuverPlan, gnc::ManeuverPlanPubSubType>(bus, bus::kPlanManeuver, o, clock, forged_plan));
  std::cout << nlohmann::json{{"mode", "samples"}, {"clock_seen", clock.seen}, {"topics", topics}}.dump() << std::endl;
  return 0;
}

// One malformed (or, where stated, harmless) ground command. `id` is the id to send ("" for the empty-id kind).
struct ForgedCommand {
  std::string what;
  gnc::GroundCommand command;
};

ForgedCommand forged_ground_command(long i) {
  static const std::vector<std::string> kinds = {
      "empty_id", "non_utf8_id", "unknown_kind", "nan_duration", "inf_time_scale", "negative_time_scale",
      "tiny_time_scale", "start_in_1e15_s", "denormal_duration", "unknown_attitude", "non_utf8_attitude",
      "unknown_algorithm", "hold_unknown_attitude", "ack_unknown_alarm", "control_bytes_id", "start_garbage"};
  const std::string& what = kinds[std::size_t(i) % kinds.size()];
  gnc::GroundCommand c;
  c.header().source("test-forger");
  c.header().seq(std::uint64_t(i));
  c.command_id("fz-" + std::to_string(i));
  c.kind(gnc::GROUND_MANEUVER);
  c.to_attitude("-XVV");
  c.algorithm("eigenaxis");
  c.start("now");
  c.duration_min(10.0);
  if (what == "empty_id") c.command_id("");
  if (what == "non_utf8_id") c.command_id("fz-" + std::to_string(i) + "-\xff\xfe");
  if (what == "unknown_kind") c.kind(static_cast<gnc::GroundCommandKind>(100 + i % 7));
  if (what == "nan_duration") c.duration_min(kNaN);
  if (what == "inf_time_scale") c.kind(gnc::GROUND_SET_TIME_SCALE), c.time_scale(kInf);
  if (what == "negative_time_scale") c.kind(gnc::GROUND_SET_TIME_SCALE), c.time_scale(-1.0);
  if (what == "tiny_time_scale") c.kind(gnc::GROUND_SET_TIME_SCALE), c.time_scale(1e-5);
  if (what == "start_in_1e15_s") c.start("t=1e15");
  if (what == "denormal_duration") c.duration_min(4.9e-324);
  if (what == "unknown_attitude") c.to_attitude("+QQQ");
  if (what == "non_utf8_attitude") c.to_attitude("ypr:\xff,0,0");
  if (what == "unknown_algorithm") c.algorithm("warp");
  if (what == "hold_unknown_attitude") c.kind(gnc::GROUND_HOLD), c.to_attitude("ypr:1,2");
  if (what == "ack_unknown_alarm") c.kind(gnc::GROUND_ACK_ALARM), c.alarm_id("no-such-alarm-" + std::to_string(i));
  if (what == "control_bytes_id") c.command_id("fz-" + std::to_string(i) + "-\x1b[2J\x07");
  if (what == "start_garbage") c.start("t=\x01\x02" + std::to_string(i));
  return {what, c};
}

int forge_commands(const Options& o) {
  bus::Bus bus({o.domain, o.profiles, "test-forger", o.security});
  std::mutex mutex;
  std::map<std::string, Clock::time_point> sent_at;  // tracked ids
  std::map<std::string, double> terminal_after_s;
  std::map<std::string, std::string> reason_of;
  long empty_id_rejections = 0;
  bus::Reader<gnc::CommandAck, gnc::CommandAckPubSubType> acks(bus, bus::kGroundAck, [&](const gnc::CommandAck& a, const auto&) {
    const auto s = a.state();
    if (s != gnc::ACK_REJECTED && s != gnc::ACK_COMPLETED && s != gnc::ACK_ABORTED && s != gnc::ACK_FAILED) return;
    const std::string id = a.command_id().to_string();
    std::lock_guard lock(mutex);
    if (id.empty()) {
      ++empty_id_rejections;
      return;
    }
    const auto it = sent_at.find(id);
    if (it == sent_at.end() || terminal_after_s.count(id)) return;
    terminal_after_s[id] = std::chrono::duration<double>(Clock::now() - it->second).count();
    reason_of[id] = a.reason().to_string();
  });
  bus::Writer<gnc::GroundCommand, gnc::GroundCommandPubSubType> writer(bus, bus::kGroundCommand);
  const auto match_timeout = std::chrono::milliseconds(long(o.match_timeout_s * 1000));
  const bool matched = wait_for_victims(bus, writer, victims_of(o, bus::kGroundCommand.name), 3, o.match_timeout_s);
  acks.wait_for_writers(3, match_timeout);
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  std::map<std::string, long> by_kind;
  long empty_sent = 0, unacknowledged_batches = 0, write_failures = 0;
  const auto period = std::chrono::duration<double>(1.0 / o.rate_hz);
  auto next = Clock::now();
  for (long i = 0; i < o.count; ++i) {
    const ForgedCommand f = forged_ground_command(i);
    const std::string id = f.command.command_id().to_string();
    {
      std::lock_guard lock(mutex);
      if (id.empty()) ++empty_sent;
      else sent_at[id] = Clock::now();
    }
    if (!writer.write(f.command)) ++write_failures;
    ++by_kind[f.what];
    if (i % 16 == 15 && !writer.wait_for_acknowledgments(std::chrono::milliseconds(500))) ++unacknowledged_batches;
    next += std::chrono::duration_cast<Clock::duration>(period);
    std::this_thread::sleep_until(next);
  }
  std::this_thread::sleep_for(std::chrono::duration<double>(o.ack_wait_s));
  std::lock_guard lock(mutex);
  double worst = 0.0;
  long within = 0;
  nlohmann::json missing = nlohmann::json::array(), reasons = nlohmann::json::object();
  for (const auto& [id, t0] : sent_at) {
    const auto it = terminal_after_s.find(id);
    if (it == terminal_after_s.end()) {
      if (missing.size() < 20) missing.push_back(bus::printable(id));
      continue;
    }
    worst = std::max(worst, it->second);
    if (it->second <= 2.0) ++within;
    const std::string& r = reason_of[id];
    if (reasons.size() < 40 && !reasons.contains(bus::printable(r))) reasons[bus::printable(r)] = bus::printable(id);
  }
  std::cout << nlohmann::json{{"mode", "commands"}, {"matched", matched}, {"readers", writer.matched()}, {"sent", o.count}, {"tracked", sent_at.size()},
                              {"terminal", terminal_after_s.size()}, {"terminal_within_2s", within}, {"worst_s", worst},
                              {"empty_id_sent", empty_sent}, {"unacknowledged_batches", unacknowledged_batches}, {"write_failures", write_failures}, {"empty_id_rejections", empty_id_rejections},
                              {"missing", missing}, {"by_kind", by_kind}, {"reasons", reasons}}
                   .dump()
            << std::endl;
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  CLI::App app{"gnc-test-forger: forged samples and malformed ground commands from an authorised peer (tests only)", "gnc-test-forger"};
  app.add_option("mode", o.mode, "samples | commands | rendezvous")
      ->required()
      ->check(CLI::IsMember({"samples", "commands", "rendezvous"}));
  app.add_option("--domain", o.domain, "DDS domain")->required();
  app.add_option("--dds-profiles", o.profiles, "Fast DDS XML profiles");
  app.add_option("--count", o.count, "Samples per topic (samples) or commands (commands)")->check(CLI::Range(1L, 1000000L));
  app.add_option("--rate-hz", o.rate_hz, "At most this many samples per second")->check(CLI::Range(1.0, 1e6));
  app.add_option("--match-timeout-s", o.match_timeout_s, "Wall seconds to wait for the services to match")
      ->check(CLI::Range(0.0, 120.0));
  app.add_flag("--with-observers", o.with_observers, "Wait for the observers that read a topic (the recorder) too");
  app.add_option("--topology", o.topology_path, "Topology file (default: $GNC_TOPOLOGY or deploy/graph/topology.json)");
  app.add_option("--ack-wait-s", o.ack_wait_s, "commands: wall seconds to wait for acks after the last one; rendezvous: for each answer")->check(CLI::Range(0.0, 60.0));
  app.add_option("--case", o.case_path, "rendezvous: a valid case file (tests/data/rendezvous)");
  gnc::runtime::add_security_options(app, o.security);
  CLI11_PARSE(app, argc, argv);
  if (o.security.identity.empty()) o.security.identity = "test-forger";
  o.security.shared_memory = false;  // a short-lived peer, like gnc-ground: UDP only
  try {
    if (o.mode == "rendezvous") {
      if (o.case_path.empty()) throw std::runtime_error("rendezvous needs --case");
      return gnc::test_tools::forge_rendezvous({o.domain, o.profiles, o.security, o.case_path, o.match_timeout_s, o.ack_wait_s});
    }
    return o.mode == "samples" ? forge_samples(o) : forge_commands(o);
  } catch (const std::exception& e) {
    std::cerr << "gnc-test-forger: error: " << e.what() << '\n';
    return 2;
  }
}
