// bench_bus_latency: ping-pong latency of the GN&C bus (issue 3, item 7; target one-way p99 <= 0.5 ms).
//
// Two processes (the pong side is forked before any DDS entity exists, or started separately with
// --role pong) exchange a real IDL type through the project's Bus/Writer/Reader on two private topics,
// bench/ping and bench/pong, with that type's QoS pair from deploy/dds/profiles.xml (reliable, volatile,
// KEEP_LAST 50, deadline 2 s, liveliness 1 s):
//   --type command  gnc::AttitudeCommand, profile attitude_command (default). fastddsgen 2.3 does not mark it
//                   bounded (enum member), so Fast DDS 2.9 carries it over the shared-memory transport.
//   --type state    gnc::AttitudeState, profile attitude_state: bounded, so Fast DDS uses data-sharing; this is
//                   how ephemeris/state, attitude/state and thermal/status travel in the lockstep chain.
// The ping side sends one sample per period at each requested rate, waits for its echo and records:
//   one-way = RTT / 2                      the reported figure (RTT on the ping side's steady_clock)
//   direct ping->pong, pong->ping          cross-check: both processes read the same CLOCK_MONOTONIC
//   pong turnaround                        receive-to-reply time inside the pong process
// --handoff direct: timestamps and the reply are taken in the DDS listener callback (the bus alone);
// --handoff queue: each side hands the sample to another thread through runtime::EventQueue first, as every
// service does, so a hop costs what a service hop costs.
#include <dirent.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <mutex>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <CLI/CLI.hpp>

#include "bus/bus.hpp"
#include "runtime/event_queue.hpp"
#include "runtime/service_options.hpp"
#include "runtime/shutdown.hpp"
#include "gnc_attitude.h"
#include "gnc_attitudePubSubTypes.h"

namespace {

using namespace gnc;
using Clock = std::chrono::steady_clock;

constexpr const char* kEndId = "bench-end";

std::uint64_t now_ns() {
  return static_cast<std::uint64_t>(std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now().time_since_epoch()).count());
}

struct Options {
  std::string role = "both";  // both (fork pong) | ping | pong
  int domain = 70;
  std::vector<double> rates_hz{10.0, 100.0};
  int samples = 300;
  int warmup = 20;
  std::string handoff = "direct";  // direct | queue
  std::string profiles;            // empty: $GNC_DDS_PROFILES or deploy/dds/profiles.xml
  std::string type = "command";    // command (gnc::AttitudeCommand) | state (gnc::AttitudeState)
  std::string profile;             // empty: the type's own topic profile
  std::string ping_topic = "bench/ping";
  std::string pong_topic = "bench/pong";
  double match_timeout_s = 20.0;
  double reply_timeout_s = 1.0;
  bool json = false;
  bool quiet = false;
  bus::BusSecurity security;  // identities bench-ping / bench-pong (bench/bus_latency/identities.json) unless --insecure
};

bus::BusSecurity as_identity(const Options& o, const char* identity) {
  bus::BusSecurity s = o.security;
  s.identity = identity;
  return s;
}

gnc::Header make_header(const char* source, std::uint64_t seq) {
  gnc::Header h;
  h.source(source);
  h.seq(seq);
  gnc::SimTime st;
  st.t_s(static_cast<double>(seq) * 0.1);
  st.tick(0);  // send time, ns on CLOCK_MONOTONIC (set just before write)
  h.stamp(st);
  return h;
}

gnc::Vector3 vec(double x, double y, double z) {
  gnc::Vector3 v;
  v.x(x); v.y(y); v.z(z);
  return v;
}

gnc::Quaternion quat() {
  gnc::Quaternion q;
  q.w(0.7071067811865476); q.x(0.0); q.y(0.7071067811865476); q.z(0.0);
  return q;
}

// The sample types: the real IDL structs with every field set. The pong side's receive and send times (ns)
// travel back in a Vector3 field (exact in a double below 2^53 ns).
template <typename T>
struct Sample;

// attitude/command as the planner streams it: not bounded for fastddsgen 2.3 (enum member), so Fast DDS
// delivers it through the shared-memory transport.
template <>
struct Sample<gnc::AttitudeCommand> {
  using PubSubType = gnc::AttitudeCommandPubSubType;
  static constexpr const char* kName = "gnc::AttitudeCommand";
  static constexpr const char* kProfile = "attitude_command";
  static gnc::AttitudeCommand make(std::uint64_t seq) {
    gnc::AttitudeCommand c;
    c.header(make_header("bench-ping", seq));
    c.command_id("maneuver-123456-78901234-1");
    c.mode(gnc::COMMAND_MANEUVER);
    c.streaming(true);
    c.q_B_I(quat());
    c.q_B_L(quat());
    c.w_B(vec(1.0e-4, -1.1e-3, 2.0e-5));
    c.w_dot_B(vec(1.0e-7, -2.0e-7, 3.0e-8));
    c.tau_ff_B(vec(0.0, 0.0, 12.5));
    return c;
  }
  static gnc::Vector3& times(gnc::AttitudeCommand& c) { return c.tau_ff_B(); }
  static std::size_t cdr_size(const gnc::AttitudeCommand& c) { return gnc::AttitudeCommand::getCdrSerializedSize(c); }
};

// attitude/state as the actuator publishes it: bounded, so Fast DDS uses data-sharing between processes.
template <>
struct Sample<gnc::AttitudeState> {
  using PubSubType = gnc::AttitudeStatePubSubType;
  static constexpr const char* kName = "gnc::AttitudeState";
  static constexpr const char* kProfile = "attitude_state";
  static gnc::AttitudeState make(std::uint64_t seq) {
    gnc::AttitudeState s;
    s.header(make_header("bench-ping", seq));
    s.q_B_I(quat());
    s.q_B_L(quat());
    s.yaw_deg(1.0); s.pitch_deg(-179.5); s.roll_deg(0.25);
    s.w_B(vec(1.0e-4, -1.1e-3, 2.0e-5));
    s.tau_cmd_B(vec(1.0, 2.0, 3.0));
    s.tau_applied_B(vec(1.0, 2.0, 3.0));
    s.tau_env_B(vec(0.0, 0.0, 0.5));
    s.propellant_kg(12.5);
    s.mode("TRACKING");
    s.command_id("maneuver-123456-78901234-1");
    s.attitude_error_deg(0.01);
    return s;
  }
  static gnc::Vector3& times(gnc::AttitudeState& s) { return s.tau_env_B(); }
  static std::size_t cdr_size(const gnc::AttitudeState& s) { return gnc::AttitudeState::getCdrSerializedSize(s); }
};

struct Stats {
  std::size_t n = 0;
  double median = 0, p90 = 0, p99 = 0, max = 0, min = 0, mean = 0;
};

// Nearest-rank percentiles.
Stats stats_of(std::vector<double> v) {
  Stats s;
  s.n = v.size();
  if (v.empty()) return s;
  std::sort(v.begin(), v.end());
  auto rank = [&](double p) { return v[static_cast<std::size_t>(std::max(0.0, std::ceil(p / 100.0 * static_cast<double>(v.size())) - 1.0))]; };
  s.median = rank(50);
  s.p90 = rank(90);
  s.p99 = rank(99);
  s.max = v.back();
  s.min = v.front();
  double sum = 0;
  for (double x : v) sum += x;
  s.mean = sum / static_cast<double>(v.size());
  return s;
}

std::string json_stats(const Stats& s) {
  std::ostringstream o;
  o.setf(std::ios::fixed);
  o.precision(1);
  o << "{\"median\": " << s.median << ", \"p90\": " << s.p90 << ", \"p99\": " << s.p99 << ", \"max\": " << s.max << ", \"min\": " << s.min
    << ", \"mean\": " << s.mean << "}";
  return o.str();
}

struct RateResult {
  double rate_hz = 0;
  int sent = 0, lost = 0;
  Stats one_way, rtt, ping_to_pong, pong_to_ping, turnaround;
};

// ---------------------------------------------------------------------------------------------------- pong

std::string profile_of(const Options& o, const char* type_profile) { return o.profile.empty() ? type_profile : o.profile; }

template <typename T>
int run_pong(const Options& o) {
  using S = Sample<T>;
  const std::string profile = profile_of(o, S::kProfile);
  bus::Bus bus({o.domain, o.profiles, "bench-bus-latency-pong", as_identity(o, "bench-pong")});
  bus::Writer<T, typename S::PubSubType> writer(bus, {o.pong_topic, profile});
  runtime::EventQueue events;
  bool end = false;
  auto reply = [&](T c, std::uint64_t received_ns) {
    if (c.command_id() == kEndId) {
      end = true;
      return;
    }
    S::times(c).x(static_cast<double>(received_ns));
    S::times(c).y(static_cast<double>(now_ns()));
    c.header().source("bench-pong");
    writer.write(c);
  };
  const bool direct = o.handoff == "direct";
  std::mutex end_mutex;
  bus::Reader<T, typename S::PubSubType> reader(bus, {o.ping_topic, profile}, [&](const T& c, const auto&) {
    const std::uint64_t t = now_ns();
    if (direct) {
      std::lock_guard lock(end_mutex);
      reply(c, t);
    } else {
      events.post([&reply, c, t] { reply(c, t); });
    }
  });
  while (!runtime::shutdown_requested()) {
    events.run_for(std::chrono::milliseconds(20));
    std::lock_guard lock(end_mutex);
    if (end) break;
  }
  // Let the last reply's acknowledgement go out before the participant goes.
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  return 0;
}

// ---------------------------------------------------------------------------------------------------- ping

struct Echo {
  std::uint64_t seq = 0, received_ns = 0, pong_rx_ns = 0, pong_tx_ns = 0, sent_ns = 0;
};

template <typename T>
int run_ping(const Options& o, std::vector<RateResult>& results, std::size_t& cdr_bytes) {
  using S = Sample<T>;
  const std::string profile = profile_of(o, S::kProfile);
  bus::Bus bus({o.domain, o.profiles, "bench-bus-latency-ping", as_identity(o, "bench-ping")});
  bus::Writer<T, typename S::PubSubType> writer(bus, {o.ping_topic, profile});
  std::mutex mutex;
  std::condition_variable cv;
  std::optional<Echo> echo;
  runtime::EventQueue events;
  const bool direct = o.handoff == "direct";
  auto take = [&](T c, std::uint64_t t) {
    Echo e;
    e.seq = c.header().seq();
    e.received_ns = t;
    e.sent_ns = c.header().stamp().tick();
    e.pong_rx_ns = static_cast<std::uint64_t>(S::times(c).x());
    e.pong_tx_ns = static_cast<std::uint64_t>(S::times(c).y());
    {
      std::lock_guard lock(mutex);
      echo = e;
    }
    cv.notify_one();
  };
  bus::Reader<T, typename S::PubSubType> reader(bus, {o.pong_topic, profile}, [&](const T& c, const auto&) {
    if (direct) {
      take(c, now_ns());
    } else {
      events.post([&take, c] { take(c, now_ns()); });
    }
  });
  // In queue mode a helper thread plays the service's main loop; the measuring thread waits on `cv`.
  std::atomic<bool> stop_loop{false};
  std::thread loop;
  if (!direct) loop = std::thread([&] { while (!stop_loop.load()) events.run_for(std::chrono::milliseconds(20)); });

  const auto match_timeout = std::chrono::milliseconds(static_cast<long>(o.match_timeout_s * 1000));
  if (!writer.wait_for_readers(1, match_timeout) || !reader.wait_for_writers(1, match_timeout)) {
    std::cerr << "bench_bus_latency: ping: no pong matched within " << o.match_timeout_s << " s on domain " << o.domain << '\n';
    stop_loop = true;
    if (loop.joinable()) loop.join();
    return 3;
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(200));  // both pairs matched on both sides

  std::uint64_t seq = 0;
  const auto reply_timeout = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(o.reply_timeout_s));
  for (double rate : o.rates_hz) {
    RateResult r;
    r.rate_hz = rate;
    std::vector<double> rtt, p2p, p2i, turn;
    const auto period = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / rate));
    auto next = Clock::now();
    for (int i = 0; i < o.warmup + o.samples && !runtime::shutdown_requested(); ++i) {
      std::this_thread::sleep_until(next);
      next += period;
      auto sample = S::make(++seq);
      cdr_bytes = S::cdr_size(sample) + 4;  // + encapsulation header
      {
        std::lock_guard lock(mutex);
        echo.reset();
      }
      const std::uint64_t t0 = now_ns();
      auto h = sample.header();
      h.stamp().tick(t0);
      sample.header(h);
      writer.write(sample);
      std::unique_lock lock(mutex);
      const bool got = cv.wait_until(lock, Clock::now() + reply_timeout, [&] { return echo && echo->seq == seq; });
      if (i < o.warmup) continue;
      ++r.sent;
      if (!got) {
        ++r.lost;
        continue;
      }
      const Echo e = *echo;
      rtt.push_back(static_cast<double>(e.received_ns - e.sent_ns) / 1e3);
      p2p.push_back((static_cast<double>(e.pong_rx_ns) - static_cast<double>(e.sent_ns)) / 1e3);
      p2i.push_back((static_cast<double>(e.received_ns) - static_cast<double>(e.pong_tx_ns)) / 1e3);
      turn.push_back((static_cast<double>(e.pong_tx_ns) - static_cast<double>(e.pong_rx_ns)) / 1e3);
    }
    std::vector<double> ow(rtt.size());
    std::transform(rtt.begin(), rtt.end(), ow.begin(), [](double x) { return x / 2.0; });
    r.one_way = stats_of(ow);
    r.rtt = stats_of(rtt);
    r.ping_to_pong = stats_of(p2p);
    r.pong_to_ping = stats_of(p2i);
    r.turnaround = stats_of(turn);
    results.push_back(r);
    if (!o.quiet && !o.json)
      std::cerr << "bench_bus_latency: " << rate << " Hz done (" << r.sent - r.lost << "/" << r.sent << " echoes)\n";
  }
  // Tell the pong side to stop; wait for the acknowledgement so it is not lost with our participant.
  auto end = S::make(++seq);
  end.command_id(kEndId);
  writer.write(end);
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  stop_loop = true;
  if (loop.joinable()) loop.join();
  return runtime::shutdown_requested() ? 130 : 0;
}

// Fast DDS shared-memory port segments of this domain left in /dev/shm (RTPS ports 7400 + 250 * domain ...).
int shm_ports_left(int domain) {
  int n = 0;
  const int lo = 7400 + 250 * domain, hi = lo + 250;
  if (DIR* dir = ::opendir("/dev/shm")) {
    while (const dirent* e = ::readdir(dir)) {
      int port = 0;
      if (std::sscanf(e->d_name, "fastrtps_port%d", &port) == 1 && port >= lo && port < hi) ++n;
    }
    ::closedir(dir);
  }
  return n;
}

struct Run {
  std::string type_name, profile, mode;
  std::size_t cdr_bytes = 0;
  double load1 = -1;
  int shm_left = -1;  // -1: not checked (one side only)
};

void print(const Options& o, const std::vector<RateResult>& results, const Run& run) {
  const std::string profiles = o.profiles.empty() ? bus::default_profiles_path() : o.profiles;
  bool pass = !results.empty();
  for (const auto& r : results) pass = pass && r.lost == 0 && r.one_way.n > 0 && r.one_way.p99 <= 500.0;
  if (o.json) {
    std::cout << "{\"bench\": \"bus_latency\", \"type\": \"" << run.type_name << "\", \"cdr_bytes\": " << run.cdr_bytes << ", \"topics\": [\""
              << o.ping_topic << "\", \"" << o.pong_topic << "\"], \"qos_profile\": \"" << run.profile << "\", \"profiles_file\": \"" << profiles
              << "\", \"domain\": " << o.domain << ", \"processes\": \"" << run.mode << "\", \"handoff\": \"" << o.handoff
              << "\", \"method\": \"one_way = RTT/2, RTT on the ping side's steady_clock; ping_to_pong/pong_to_ping read the shared CLOCK_MONOTONIC\", "
                 "\"unit\": \"us\", \"warmup\": "
              << o.warmup << ", \"loadavg_1min\": " << run.load1 << ", \"cpus\": " << std::thread::hardware_concurrency()
              << ", \"shm_ports_left\": " << run.shm_left << ", \"target_p99_us\": 500, \"rates\": [";
    for (std::size_t i = 0; i < results.size(); ++i) {
      const auto& r = results[i];
      std::cout << (i ? ", " : "") << "{\"rate_hz\": " << r.rate_hz << ", \"samples\": " << r.sent << ", \"lost\": " << r.lost
                << ", \"one_way_us\": " << json_stats(r.one_way) << ", \"rtt_us\": " << json_stats(r.rtt)
                << ", \"ping_to_pong_us\": " << json_stats(r.ping_to_pong) << ", \"pong_to_ping_us\": " << json_stats(r.pong_to_ping)
                << ", \"pong_turnaround_us\": " << json_stats(r.turnaround) << "}";
    }
    std::cout << "], \"pass\": " << (pass ? "true" : "false") << "}\n";
    return;
  }
  std::printf("bus latency: %s (%zu bytes CDR) on %s <-> %s, QoS %s from %s\n", run.type_name.c_str(), run.cdr_bytes, o.ping_topic.c_str(),
              o.pong_topic.c_str(), run.profile.c_str(), profiles.c_str());
  std::printf("domain %d, %s, hand-off %s, %u CPUs, load %.2f; one-way = RTT/2 (steady_clock), p->q = ping->pong on the shared\n"
              "CLOCK_MONOTONIC, turn = pong's receive-to-reply; microseconds\n",
              o.domain, run.mode.c_str(), o.handoff.c_str(), std::thread::hardware_concurrency(), run.load1);
  std::printf("%7s %7s %5s | %8s %8s %8s %8s | %8s %8s | %8s %8s | %8s\n", "rate_Hz", "samples", "lost", "ow_med", "ow_p90", "ow_p99", "ow_max",
              "rtt_med", "rtt_p99", "p->q_med", "p->q_p99", "turn_med");
  for (const auto& r : results)
    std::printf("%7g %7d %5d | %8.1f %8.1f %8.1f %8.1f | %8.1f %8.1f | %8.1f %8.1f | %8.1f\n", r.rate_hz, r.sent, r.lost, r.one_way.median,
                r.one_way.p90, r.one_way.p99, r.one_way.max, r.rtt.median, r.rtt.p99, r.ping_to_pong.median, r.ping_to_pong.p99,
                r.turnaround.median);
  if (run.shm_left >= 0) std::printf("/dev/shm port segments of domain %d left after both sides exited: %d\n", o.domain, run.shm_left);
  std::printf("target one-way p99 <= 500 us: %s\n", pass ? "PASS" : "FAIL");
}

template <typename T>
int run_roles(const Options& o) {
  using S = Sample<T>;
  if (o.role == "pong") return run_pong<T>(o);
  std::vector<RateResult> results;
  Run run;
  run.type_name = S::kName;
  run.profile = profile_of(o, S::kProfile);
  auto finish = [&](int rc) {
    double load[1] = {-1};
    if (::getloadavg(load, 1) == 1) run.load1 = load[0];
    if (rc == 0 || rc == 130) print(o, results, run);
    return rc;
  };
  if (o.role == "ping") {
    run.mode = "2 processes (pong started separately)";
    return finish(run_ping<T>(o, results, run.cdr_bytes));
  }
  run.mode = "2 processes (pong forked)";
  // Fork before any DDS entity (and thread) exists in this process.
  std::fflush(nullptr);
  const pid_t child = ::fork();
  if (child < 0) {
    std::perror("bench_bus_latency: fork");
    return 2;
  }
  if (child == 0) {
    int rc = 2;
    try {
      rc = run_pong<T>(o);
    } catch (const std::exception& e) {
      std::cerr << "bench_bus_latency: pong: " << e.what() << '\n';
    }
    std::fflush(nullptr);
    ::_exit(rc);
  }
  int rc = 2;
  try {
    rc = run_ping<T>(o, results, run.cdr_bytes);
  } catch (const std::exception& e) {
    std::cerr << "bench_bus_latency: ping: " << e.what() << '\n';
  }
  // The pong side stops on the end sample; make sure it does (and deletes its participant) either way.
  int status = 0;
  const auto until = Clock::now() + std::chrono::seconds(5);
  bool reaped = false;
  while (Clock::now() < until) {
    if (::waitpid(child, &status, WNOHANG) == child) {
      reaped = true;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  if (!reaped) {
    ::kill(child, SIGTERM);
    ::waitpid(child, &status, 0);
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) std::cerr << "bench_bus_latency: pong side ended abnormally (status " << status << ")\n";
  run.shm_left = shm_ports_left(o.domain);
  if (run.shm_left > 0) std::cerr << "bench_bus_latency: " << run.shm_left << " /dev/shm port segment(s) of domain " << o.domain << " left\n";
  return finish(rc);
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  CLI::App app{"bench_bus_latency: ping-pong latency of a GN&C bus sample (gnc::AttitudeCommand by default), one-way = RTT/2",
               "bench_bus_latency"};
  app.add_option("--role", o.role, "both: fork the pong side (default); ping or pong: one side, run the other separately")
      ->check(CLI::IsMember({"both", "ping", "pong"}))->capture_default_str();
  app.add_option("--domain", o.domain, "DDS domain id (use a private one)")->check(CLI::Range(0, 200))->capture_default_str();
  app.add_option("--rate-hz", o.rates_hz, "Send rates, one run each (comma-separated)")->delimiter(',')->check(CLI::Range(0.1, 10000.0))
      ->capture_default_str();
  app.add_option("--samples", o.samples, "Measured exchanges per rate")->check(CLI::Range(1, 10000000))->capture_default_str();
  app.add_option("--warmup", o.warmup, "Exchanges discarded before each rate's measurement")->check(CLI::Range(0, 100000))->capture_default_str();
  app.add_option("--type", o.type, "command: gnc::AttitudeCommand (shared-memory transport); state: gnc::AttitudeState (data-sharing)")
      ->check(CLI::IsMember({"command", "state"}))->capture_default_str();
  app.add_option("--handoff", o.handoff, "direct: reply/timestamp in the DDS callback; queue: through runtime::EventQueue like the services")
      ->check(CLI::IsMember({"direct", "queue"}))->capture_default_str();
  runtime::add_security_options(app, o.security);
  app.add_option("--dds-profiles", o.profiles, "Fast DDS XML profiles (default: $GNC_DDS_PROFILES or deploy/dds/profiles.xml)");
  app.add_option("--profile", o.profile, "QoS profile pair w.<name>/r.<name> for both topics (default: attitude_command or attitude_state)");
  app.add_option("--ping-topic", o.ping_topic, "Topic ping -> pong")->capture_default_str();
  app.add_option("--pong-topic", o.pong_topic, "Topic pong -> ping")->capture_default_str();
  app.add_option("--match-timeout-s", o.match_timeout_s, "Wait this long for the other side")->check(CLI::Range(0.1, 600.0))->capture_default_str();
  app.add_option("--reply-timeout-s", o.reply_timeout_s, "An echo later than this counts as lost")->check(CLI::Range(0.001, 60.0))->capture_default_str();
  app.add_flag("--json", o.json, "One JSON object on stdout");
  app.add_flag("--quiet", o.quiet, "No progress on stderr");
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "bench_bus_latency: error: " << e.what() << " (see --help)\n";
    return 2;
  }
  runtime::install_shutdown_handlers();
  try {
    return o.type == "state" ? run_roles<gnc::AttitudeState>(o) : run_roles<gnc::AttitudeCommand>(o);
  } catch (const std::exception& e) {
    std::cerr << "bench_bus_latency: error: " << e.what() << '\n';
    return 2;
  }
}
