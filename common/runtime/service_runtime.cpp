#include "runtime/service_runtime.hpp"

#include <filesystem>
#include <stdexcept>
#include <thread>

#include "runtime/fault_injection.hpp"
#include "runtime/shutdown.hpp"
#include "runtime/systemd_notify.hpp"

namespace gnc::runtime {
namespace {

constexpr int kCheckpointVersion = 1;
// The logic loop proves it is alive this often; the liveliness lease (deploy/dds/profiles.xml) is 1 s.
constexpr auto kAssertPeriod = std::chrono::milliseconds(100);
// A handshake normally completes in well under a second here; a peer still pending after this long is stalled.
constexpr double kAuthenticationStallS = 10.0;

}  // namespace

ServiceRuntime::ServiceRuntime(bus::Bus& bus, std::string service, const ServiceOptions& options)
    : bus_(bus), service_(std::move(service)), log_(service_), events_(options.event_queue_capacity) {
  const auto whole = load_topology(options.topology_path);
  topology_ = whole.of(service_);
  for (const auto& topic : topology_.writes) observers_of_[topic] = whole.observers_reading(topic);
  declare(bus::kSystemHealth, false);
  health_ = std::make_unique<HealthReporter>(bus_, service_);
  if (bus_.insecure())
    log_.warn("INSECURE: running without DDS-Security (--insecure): any participant on the domain can read and "
              "command this service");
  if (options.state_dir.empty()) {
    log_.warn("no --state-dir: state is not persisted, a restart starts from scratch");
    return;
  }
  std::filesystem::create_directories(options.state_dir);
  // Saved at control rate by some services: the two-slot file writes in place (see persist/slot_file.hpp).
  checkpoint_file_ = std::make_unique<persist::SlotFile>(options.state_dir, service_ + ".checkpoint",
                                                         service_ + "/" + std::to_string(kCheckpointVersion));
  if (auto doc = checkpoint_file_->load()) {
    try {
      seen_ = persist::CommandDedupe::from_json(doc->at("seen_commands"));
      if (const auto& state = doc->at("state"); !state.is_null()) {  // null: only command ids were saved yet
        restored_ = state;
        last_state_text_ = state.dump();
      }
      log_.info("restoring from " + checkpoint_file_->path().string() + " (" + std::to_string(seen_.size()) + " command ids seen)");
    } catch (const std::exception& e) {
      log_.warn(std::string("checkpoint not restored: ") + e.what() + "; starting from scratch");
    }
  } else if (!checkpoint_file_->last_reason().empty()) {
    log_.warn("checkpoint not restored: " + checkpoint_file_->last_reason() + "; starting from scratch");
  }
}

void ServiceRuntime::declare(const bus::TopicSpec& spec, bool read) {
  const std::string topic(spec.name);
  const auto& declared = read ? topology_.reads : topology_.writes;
  if (!declared.count(topic))
    throw TopologyError(service_ + " " + (read ? "reads " : "writes ") + topic + " but the topology file does not say so");
  (read ? created_reads_ : created_writes_).insert(topic);
}

void ServiceRuntime::verify_endpoints() const {
  for (const auto& t : topology_.reads)
    if (!created_reads_.count(t)) throw TopologyError("topology says " + service_ + " reads " + t + " but it has no such reader");
  for (const auto& t : topology_.writes)
    if (!created_writes_.count(t)) throw TopologyError("topology says " + service_ + " writes " + t + " but it has no such writer");
}

bool ServiceRuntime::post(std::function<void()> work) {
  if (events_.post(std::move(work))) return true;
  if (events_.dropped() % 1000 == 1)
    log_.error("event queue full (" + std::to_string(events_.capacity()) + "): " + std::to_string(events_.dropped()) +
               " samples dropped so far (counted on health)");
  return false;
}

void ServiceRuntime::on_ground_commands(std::set<gnc::GroundCommandKind> kinds, std::function<void(const gnc::GroundCommand&)> handler) {
  command_kinds_ = std::move(kinds);
  command_handler_ = std::move(handler);
  declare(bus::kGroundAck, false);
  acks_ = std::make_unique<AckPublisher>(bus_, service_);
  // Not through the sample gate: a command is never dropped in silence, on_ground_command answers every one.
  declare(bus::kGroundCommand, true);
  command_reader_ = std::make_unique<bus::Reader<gnc::GroundCommand, gnc::GroundCommandPubSubType>>(
      bus_, bus::kGroundCommand, [this](const gnc::GroundCommand& c, const auto&) { post([this, c] { on_ground_command(c); }); });
  deadline_sources_.push_back([p = command_reader_.get()] { return p->deadline_misses(); });
}

void ServiceRuntime::on_ground_command(const gnc::GroundCommand& c) {
  const auto kind = static_cast<std::int64_t>(c.kind());
  const bool known_kind = kind >= gnc::GROUND_MANEUVER && kind <= gnc::GROUND_SET_TIME_SCALE;
  // Another service's kind is its business; a kind nobody knows is answered by every receiver.
  if (known_kind && !command_kinds_.count(c.kind())) return;
  const std::string id = c.command_id().to_string();
  const auto why = bus::check_command(c);
  const auto refuse = [&](std::string_view reason) {
    ++counters_.commands_rejected;
    refusals_.count(bus::kGroundCommand.name, reason);
    ack(id, gnc::ACK_REJECTED, std::string(reason));
  };
  if (why && (id.empty() || !bus::valid_utf8(id))) {
    refuse(*why);  // answered every time: an empty or non-UTF-8 id is not an identity to remember
    return;
  }
  if (!seen_.first_time(id)) {
    ++duplicates_;
    log_.info("duplicate command " + id + " ignored");
    return;
  }
  seen_text_.clear();  // changed: dumped again by the next save
  ack(id, gnc::ACK_RECEIVED);
  if (why) {
    refuse(*why);
    save();
    return;
  }
  try {
    command_handler_(c);
  } catch (const std::exception& e) {
    // The handler's state is whatever it was when it threw; the command ends here, with the reason.
    ++counters_.errors;
    ack(id, gnc::ACK_FAILED, std::string("internal error: ") + e.what());
  }
  save();  // the id is remembered with whatever the handler changed (it may have checkpointed already)
}

void ServiceRuntime::ack(const std::string& command_id, gnc::AckState state, const std::string& reason) {
  if (!acks_) throw std::logic_error(service_ + ": ack without on_ground_commands()");
  acks_->publish(command_id, state, t_s_, reason);
  if (state == gnc::ACK_REJECTED || state == gnc::ACK_FAILED)
    log_.warn(command_id + (state == gnc::ACK_REJECTED ? " rejected: " : " failed: ") + reason);
}

void ServiceRuntime::checkpoint(const nlohmann::json& service_state) {
  if (!checkpoint_file_) return;
  try {
    last_state_text_ = service_state.dump();
  } catch (const nlohmann::json::exception& e) {  // e.g. text that is not UTF-8: keep the last good state
    ++counters_.errors;
    if (counters_.errors % 100 == 1) log_.error(std::string("checkpoint not saved: ") + e.what());
    return;
  }
  save();
}

void ServiceRuntime::save() {
  if (!checkpoint_file_) return;
  try {
    // Assembled from cached texts: the seen ids (up to 10 000) change only with a new ground command, while some
    // services save every tick.
    if (seen_text_.empty()) seen_text_ = seen_.to_json().dump();
    std::string doc;
    doc.reserve(last_state_text_.size() + seen_text_.size() + 40);
    doc += R"({"seen_commands":)";
    doc += seen_text_;
    doc += R"(,"state":)";
    doc += last_state_text_.empty() ? std::string("null") : last_state_text_;
    doc += '}';
    checkpoint_file_->save_text(doc);
  } catch (const std::exception& e) {
    ++counters_.errors;
    if (counters_.errors % 100 == 1) log_.error(std::string("checkpoint not saved: ") + e.what());
  }
}

std::string ServiceRuntime::authentication_note() {
  const auto* auth = bus_.peer_authentication();
  if (!auth) return "";
  std::string note;
  for (const auto& peer : auth->pending(kAuthenticationStallS)) {
    const std::string name = peer.name.empty() ? std::string("(unnamed)") : peer.name;
    if (stalled_peers_warned_.insert(name).second)
      log_.warn("DDS-Security: authentication with " + name + " not finished after " +
                std::to_string(static_cast<int>(peer.waiting_s)) + " s: no endpoint of it can match ours");
    note += (note.empty() ? "AUTHENTICATION PENDING with " : ", ") + name + " (" +
            std::to_string(static_cast<int>(peer.waiting_s)) + " s)";
  }
  return note.empty() ? note : note + "; ";
}

int ServiceRuntime::run(const Loop& loop) {
  verify_endpoints();
  SystemdNotifier systemd;
  systemd.ready();
  while (!shutdown_requested()) {
    if (hang_injected()) {
      log_.warn("fault injection: logic loop hung (SIGUSR2); only SIGKILL ends it");
      for (;;) std::this_thread::sleep_for(std::chrono::seconds(1));
    }
    const auto wait = loop.wait ? loop.wait() : std::chrono::milliseconds(20);
    if (slow_injected()) {
      if (!slow_logged_) log_.warn("fault injection: logic loop slowed to 20 events per 100 ms (SIGUSR1 again ends it)");
      slow_logged_ = true;
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
      events_.run_for(wait, 20);
    } else {
      if (slow_logged_) log_.info("fault injection: logic loop at full speed again");
      slow_logged_ = false;
      events_.run_for(wait);
    }
    if (loop.after_events) loop.after_events();
    const auto now = std::chrono::steady_clock::now();
    if (now - last_assert_ >= kAssertPeriod) {
      // MANUAL_BY_TOPIC liveliness: only this loop vouches for the service's writers (DDS threads do not).
      health_->assert_liveliness();
      for (const auto& assert_alive : liveliness_assertions_) assert_alive();
      last_assert_ = now;
    }
    systemd.alive(now);
    counters_.events_dropped = events_.dropped();
    counters_.duplicates_ignored = duplicates_;
    std::uint64_t misses = 0;
    for (const auto& source : deadline_sources_) misses += source();
    counters_.deadline_misses = misses;
    std::uint64_t instances = health_->instances() + (acks_ ? acks_->instances() : 0);
    for (const auto& source : instance_sources_) instances += source();
    counters_.writer_instances = instances;
    counters_.samples_refused = refusals_.total();
    if (counters_.samples_refused != refusals_reported_) {  // the breakdown is copied only when it changed
      refusals_reported_ = counters_.samples_refused;
      counters_.refusals = refusals_.by_reason();
    }
    if (now - last_auth_check_ >= std::chrono::seconds(1)) {
      last_auth_check_ = now;
      authentication_note_ = authentication_note();
      if (const auto* auth = bus_.peer_authentication()) counters_.peers_refused = auth->refused();
    }
    health_->update(loop.state ? loop.state() : "RUNNING", t_s_, counters_,
                    authentication_note_ + (loop.detail ? loop.detail() : ""));
  }
  systemd.stopping();
  log_.info("shutting down");
  return 0;
}

}  // namespace gnc::runtime
