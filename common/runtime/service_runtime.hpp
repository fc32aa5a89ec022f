#pragma once
// The one service runtime every GN&C service is a thin shell over: its endpoints (checked against the topology
// file), one logic thread fed by a bounded event queue, ground commands with the ack lifecycle and bounded,
// persistent de-duplication, a checkpoint restored before the first tick is answered, liveliness asserted by
// the logic loop on each of its writers (MANUAL_BY_TOPIC: a hung loop is LOST within the 1-s lease), health with deadline and drop counters, and the
// run loop. A service keeps only its handlers.
#include <chrono>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "bus/bus.hpp"
#include "gnc_groundPubSubTypes.h"
#include "persist/slot_file.hpp"
#include "persist/command_dedupe.hpp"
#include "runtime/ack.hpp"
#include "runtime/event_queue.hpp"
#include "runtime/health.hpp"
#include "runtime/refusals.hpp"
#include "runtime/sample_gate.hpp"
#include "runtime/service_log.hpp"
#include "runtime/service_options.hpp"
#include "runtime/topology.hpp"

namespace gnc::runtime {

class ServiceRuntime {
 public:
  // Loads the topology entry of `service` and the checkpoint in options.state_dir (if any). Throws
  // TopologyError for a service missing from the topology.
  ServiceRuntime(bus::Bus& bus, std::string service, const ServiceOptions& options);
  ServiceRuntime(const ServiceRuntime&) = delete;
  ServiceRuntime& operator=(const ServiceRuntime&) = delete;

  const std::string& name() const { return service_; }
  bus::Bus& bus() { return bus_; }
  ServiceLog& log() { return log_; }
  HealthCounters& counters() { return counters_; }
  const ParticipantTopology& topology() const { return topology_; }
  // The observers of the topology (the recorder) that read `topic`, one this service writes.
  std::set<std::string> observers_of(const std::string& topic) const {
    const auto it = observers_of_.find(topic);
    return it == observers_of_.end() ? std::set<std::string>{} : it->second;
  }

  // Input samples refused (sample checks, tick order, a handler that threw), by topic and reason.
  RefusalCounts& refusals() { return refusals_; }
  // The clock master says its control rate (the others learn it from ephemeris/state): see SampleGate.
  void set_control_rate_hz(double rate_hz) { control_rate_hz_->store(rate_hz); }

  // Endpoints. Each must be declared for this service in the topology file (else TopologyError). Reader
  // callbacks run on the logic thread, in arrival order, and see only samples their gate admitted (sample_gate.hpp);
  // an exception thrown by one is contained: that sample is counted as refused, the service goes on.
  template <typename T, typename PubSubType>
  std::unique_ptr<bus::Writer<T, PubSubType>> writer(const bus::TopicSpec& spec) {
    declare(spec, false);
    auto w = std::make_unique<bus::Writer<T, PubSubType>>(bus_, spec);
    // The service keeps its writers for as long as run() runs; the loop asserts each one's liveliness.
    liveliness_assertions_.push_back([p = w.get()] { p->assert_liveliness(); });
    instance_sources_.push_back([p = w.get()] { return p->instances(); });
    return w;
  }
  template <typename T, typename PubSubType>
  std::unique_ptr<bus::Reader<T, PubSubType>> reader(const bus::TopicSpec& spec, std::function<void(const T&)> on_sample,
                                                     std::function<void(const bus::LivelinessChange&)> on_liveliness = {}) {
    declare(spec, true);
    auto gate = std::make_shared<SampleGate<T>>(refusals_, log_, std::string(spec.name), control_rate_hz_);
    typename bus::Reader<T, PubSubType>::OnLiveliness live = [this, gate, f = std::move(on_liveliness)](const bus::LivelinessChange& c) {
      gate->on_liveliness(c.alive_count_change, c.last_writer_key);
      if (f) post([f, c] { f(c); });
    };
    auto r = std::make_unique<bus::Reader<T, PubSubType>>(
        bus_, spec,
        [this, gate, f = std::move(on_sample)](const T& s, const auto& info) {
          T sample = s;
          if (gate->admit(sample, info)) post([this, gate, f, sample = std::move(sample)] { contained(*gate, [&] { f(sample); }); });
        },
        std::move(live));
    deadline_sources_.push_back([p = r.get()] { return p->deadline_misses(); });
    return r;
  }

  // A reader that hands the logic thread only the newest sample (older ones still waiting are superseded):
  // for a consumer that must answer the present, not replay a backlog (a restarted planner's history burst).
  template <typename T, typename PubSubType>
  std::unique_ptr<bus::Reader<T, PubSubType>> latest_reader(const bus::TopicSpec& spec, std::function<void(const T&)> on_sample) {
    declare(spec, true);
    struct Mailbox {
      std::mutex mutex;
      std::optional<T> latest;
      bool posted = false;
    };
    auto box = std::make_shared<Mailbox>();
    auto gate = std::make_shared<SampleGate<T>>(refusals_, log_, std::string(spec.name), control_rate_hz_);
    auto drain = [this, box, gate, f = std::move(on_sample)] {
      std::optional<T> sample;
      {
        std::lock_guard lock(box->mutex);
        sample.swap(box->latest);
        box->posted = false;
      }
      if (sample) contained(*gate, [&] { f(*sample); });
    };
    const auto live = [gate](const bus::LivelinessChange& c) { gate->on_liveliness(c.alive_count_change, c.last_writer_key); };
    auto r = std::make_unique<bus::Reader<T, PubSubType>>(bus_, spec, [this, box, gate, drain](const T& s, const auto& info) {
      T checked = s;
      if (!gate->admit(checked, info)) return;  // checked before the mailbox: a refused sample supersedes nothing
      bool post_now = false;
      {
        std::lock_guard lock(box->mutex);
        box->latest = std::move(checked);
        post_now = !box->posted;
        box->posted = true;
      }
      if (post_now && !post(drain)) {
        std::lock_guard lock(box->mutex);
        box->posted = false;  // refused: the next sample tries again
      }
    }, live);
    deadline_sources_.push_back([p = r.get()] { return p->deadline_misses(); });
    return r;
  }

  // A reader that judges nothing: every sample DDS delivers (forged or not: judging is the consumers' business)
  // goes to `on_sample` on the logic thread with its SampleInfo (writer, sequence number, reception time), and every
  // sample without data (an instance unregistered or disposed) to `on_no_data`. For an observer that keeps what
  // arrived (the recorder, the console); backlog_samples as bus::ReaderExtras'; liveliness changes of its writers go
  // to `on_liveliness` on the logic thread.
  template <typename T, typename PubSubType>
  std::unique_ptr<bus::Reader<T, PubSubType>> unjudged_reader(const bus::TopicSpec& spec,
                                                              std::function<void(const T&, const bus::fdds::SampleInfo&)> on_sample,
                                                              std::function<void(const bus::fdds::SampleInfo&)> on_no_data,
                                                              std::int32_t backlog_samples = 0,
                                                              std::function<void(const bus::LivelinessChange&)> on_liveliness = {}) {
    declare(spec, true);
    bus::ReaderExtras extras;
    extras.backlog_samples = backlog_samples;
    const std::string topic(spec.name);
    extras.on_no_data = [this, topic, g = std::move(on_no_data)](const bus::fdds::SampleInfo& info) {
      post([this, topic, g, info] { contained_unjudged(topic, [&] { g(info); }); });
    };
    auto r = std::make_unique<bus::Reader<T, PubSubType>>(
        bus_, spec,
        [this, topic, f = std::move(on_sample)](const T& s, const bus::fdds::SampleInfo& info) {
          post([this, topic, f, s, info] { contained_unjudged(topic, [&] { f(s, info); }); });
        },
        on_liveliness ? typename bus::Reader<T, PubSubType>::OnLiveliness(
                            [this, f = std::move(on_liveliness)](const bus::LivelinessChange& c) { post([f, c] { f(c); }); })
                      : typename bus::Reader<T, PubSubType>::OnLiveliness{},
        std::move(extras));
    deadline_sources_.push_back([p = r.get()] { return p->deadline_misses(); });
    return r;
  }

  // Ground commands of these kinds (others are other services' business and ignored). Each new id is acked
  // RECEIVED and handed to `handler`; an id seen before (also before a restart) is ignored. Creates the
  // ground/command reader and the ground/ack writer.
  void on_ground_commands(std::set<gnc::GroundCommandKind> kinds, std::function<void(const gnc::GroundCommand&)> handler);
  // Publishes one ack lifecycle state at the current sim time.
  void ack(const std::string& command_id, gnc::AckState state, const std::string& reason = "");

  // How often system/health is published (1 s unless set): the recorder's progress paces the lockstep clock.
  void set_health_period(std::chrono::milliseconds period) { health_->set_period(period); }

  // Sim time for logs, acks and health.
  void set_sim_time(double t_s) { t_s_ = t_s; log_.set_sim_time(t_s); }
  double sim_time() const { return t_s_; }

  // The service part of the checkpoint found at start, if any (restored before the first tick is answered).
  const std::optional<nlohmann::json>& restored_state() const { return restored_; }
  bool restored() const { return restored_.has_value(); }
  // Saves `service_state` with the seen command ids (atomic: a crash leaves the previous checkpoint). A service
  // calls it whenever what it must not lose changed; no-op without --state-dir.
  void checkpoint(const nlohmann::json& service_state);

  // Hands work to the logic thread (bounded; refused work is counted and reported).
  bool post(std::function<void()> work);
  void wake() { events_.wake(); }
  // Runs the work already queued without waiting (after run() returned: what a service must not drop on shutdown).
  std::size_t run_pending() { return events_.run_for(std::chrono::milliseconds(0)); }

  struct Loop {
    std::function<void()> after_events;   // after each batch of events (timers, worker hand-over)
    std::function<std::string()> state;   // health state: RUNNING (default) | DEGRADED | ...
    std::function<std::string()> detail;  // health detail line
    std::function<std::chrono::milliseconds()> wait;  // max wait for events (default 20 ms)
  };
  // Runs until SIGINT/SIGTERM: events, liveliness assertion, health. Checks first that every endpoint the
  // topology declares for this service was created. Returns the process exit code.
  int run(const Loop& loop);

 private:
  void declare(const bus::TopicSpec& spec, bool read);
  // Runs one sample's handler; an exception is counted against the sample (refused: "handler error") and logged.
  template <typename T, typename F>
  void contained(SampleGate<T>& gate, F&& handler) {
    try {
      handler();
    } catch (const std::exception& e) {
      ++counters_.errors;
      gate.refuse("handler error", e.what());
    }
  }
  // An unjudged sample's handler that threw: counted as an error and logged (the first ones, then every 1000th).
  template <typename F>
  void contained_unjudged(const std::string& topic, F&& handler) {
    try {
      handler();
    } catch (const std::exception& e) {
      if (++counters_.errors <= 20 || counters_.errors % 1000 == 0)
        log_.warn(topic + ": sample handler failed (" + std::to_string(counters_.errors) + " errors so far): " + e.what());
    }
  }
  void verify_endpoints() const;
  void on_ground_command(const gnc::GroundCommand& c);
  void save();
  std::string authentication_note();  // health detail prefix naming peers whose authentication stalled

  bus::Bus& bus_;
  std::string service_;
  ParticipantTopology topology_;
  std::map<std::string, std::set<std::string>> observers_of_;  // by topic this service writes
  std::set<std::string> created_reads_, created_writes_;
  ServiceLog log_;
  EventQueue events_;
  bool slow_logged_ = false;  // fault injection: the slow loop was announced
  HealthCounters counters_;
  RefusalCounts refusals_;
  SharedControlRate control_rate_hz_ = std::make_shared<std::atomic<double>>(0.0);
  std::unique_ptr<HealthReporter> health_;
  double t_s_ = 0.0;

  std::set<gnc::GroundCommandKind> command_kinds_;
  std::function<void(const gnc::GroundCommand&)> command_handler_;
  std::unique_ptr<AckPublisher> acks_;
  std::unique_ptr<bus::Reader<gnc::GroundCommand, gnc::GroundCommandPubSubType>> command_reader_;
  persist::CommandDedupe seen_;
  std::uint64_t duplicates_ = 0;

  std::unique_ptr<persist::SlotFile> checkpoint_file_;
  std::optional<nlohmann::json> restored_;
  std::string last_state_text_;  // dumped JSON of the service state last checkpointed
  std::string seen_text_;        // dumped JSON of seen_, empty when it changed since
  std::vector<std::function<std::uint64_t()>> deadline_sources_;
  std::vector<std::function<void()>> liveliness_assertions_;
  std::vector<std::function<std::size_t()>> instance_sources_;
  std::uint64_t dropped_reported_ = 0;
  std::uint64_t refusals_reported_ = 0;
  std::chrono::steady_clock::time_point last_assert_{};
  std::chrono::steady_clock::time_point last_auth_check_{};
  std::string authentication_note_;
  std::set<std::string> stalled_peers_warned_;
};

}  // namespace gnc::runtime
