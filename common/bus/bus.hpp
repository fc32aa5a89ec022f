#pragma once
// One DomainParticipant per process, created from the named profile in deploy/dds/profiles.xml, with typed
// writers and readers whose QoS come from the per-topic profiles (set on both sides).
#include <algorithm>
#include <atomic>
#include <cstdint>
#include <chrono>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>
#include <string>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <fastdds/rtps/common/Guid.h>
#include <fastdds/rtps/common/InstanceHandle.h>
#include <fastrtps/types/TypesBase.h>

#include "bus/peer_authentication.hpp"
#include "bus/security.hpp"
#include "bus/topics.hpp"

namespace gnc::bus {

namespace fdds = eprosima::fastdds::dds;
using ReturnCode = eprosima::fastrtps::types::ReturnCode_t;

struct BusError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct BusOptions {
  int domain_id = 0;
  std::string profiles_path;     // empty: $GNC_DDS_PROFILES or the repository's deploy/dds/profiles.xml
  std::string participant_name;  // shows in discovery tools
  BusSecurity security;          // DDS-Security identity and transports (on unless security.insecure)
};

std::string default_profiles_path();

class Bus {
 public:
  // Throws BusError when the profiles file cannot be loaded or the participant cannot be created.
  explicit Bus(const BusOptions& options);
  ~Bus();
  Bus(const Bus&) = delete;
  Bus& operator=(const Bus&) = delete;

  int domain_id() const { return domain_id_; }
  // True when this participant runs without DDS-Security (--insecure): said on every health sample.
  bool insecure() const { return insecure_; }
  // Secured only (nullptr with --insecure): which discovered peers have authenticated with this participant.
  const PeerAuthentication* peer_authentication() const { return peer_authentication_.get(); }
  fdds::DomainParticipant* participant() { return participant_; }
  fdds::Publisher* publisher() { return publisher_; }
  fdds::Subscriber* subscriber() { return subscriber_; }

  // The topic of `spec`, its type registered on first use.
  template <typename PubSubType>
  fdds::Topic* topic(const TopicSpec& spec) {
    std::lock_guard lock(mutex_);
    const std::string name(spec.name);
    if (auto it = topics_.find(name); it != topics_.end()) return it->second;
    fdds::TypeSupport type(new PubSubType());
    if (type.register_type(participant_) != ReturnOk()) throw BusError("cannot register type for " + name);
    fdds::Topic* t = participant_->create_topic(name, type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
    if (!t) throw BusError("cannot create topic " + name);
    topics_.emplace(name, t);
    return t;
  }

 private:
  static ReturnCode ReturnOk() { return ReturnCode::RETCODE_OK; }
  fdds::DomainParticipant* create(fdds::DomainParticipantFactory* factory, int domain_id, const fdds::DomainParticipantQos& qos);

  int domain_id_;
  bool insecure_;
  std::unique_ptr<PeerAuthentication> peer_authentication_;  // outlives participant_ (deleted in ~Bus)
  fdds::DomainParticipant* participant_ = nullptr;
  fdds::Publisher* publisher_ = nullptr;
  fdds::Subscriber* subscriber_ = nullptr;
  std::mutex mutex_;
  std::map<std::string, fdds::Topic*> topics_;
};

void report_write_failure(const std::string& topic, std::uint64_t failures_so_far);

// Typed writer with its topic's writer profile; counts matches and samples.
template <typename T, typename PubSubType>
class Writer : private fdds::DataWriterListener {
 public:
  Writer(Bus& bus, const TopicSpec& spec) : bus_(bus), name_(spec.name) {
    writer_ = bus.publisher()->create_datawriter_with_profile(bus.topic<PubSubType>(spec), "w." + std::string(spec.profile), this,
                                                              fdds::StatusMask::publication_matched());
    if (!writer_) throw BusError("cannot create writer for " + name_ + " (profile w." + std::string(spec.profile) + ")");
    manual_by_topic_ = writer_->get_qos().liveliness().kind == fdds::MANUAL_BY_TOPIC_LIVELINESS_QOS;
    keyed_ = type_.m_isGetKeyDefined;
  }
  ~Writer() override { bus_.publisher()->delete_datawriter(writer_); }
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;

  // A failed write (no free history slot within the reliability blocking time, or a dead participant) is
  // counted, and reported on stderr -- the first one and then every 100th -- so a sample is never lost silently.
  bool write(const T& sample) {
    T copy = sample;
    const bool ok = writer_->write(&copy);
    ok ? ++written_ : ++failed_;
    if (!ok && failed_ % 100 == 1) report_write_failure(name_, failed_);
    if (ok && keyed_) registered_.insert(key_of(copy));
    return ok;
  }
  // Ends a keyed instance (by the key fields of `key_sample`): once every matched reader has acknowledged the
  // unregistration, Fast DDS drops the instance from the writer's history, so a finished ack or alarm stops
  // occupying a transient-local slot and late joiners no longer receive it.
  bool unregister(const T& key_sample) {
    T copy = key_sample;
    if (writer_->unregister_instance(&copy, fdds::HANDLE_NIL) != ReturnCode::RETCODE_OK) return false;
    registered_.erase(key_of(copy));
    return true;
  }
  // Keyed instances this writer has written and not unregistered: with KEEP_LAST depth d its history holds at
  // most d samples of each (0 for an unkeyed topic, whose history is bounded by its depth alone).
  std::size_t instances() const { return registered_.size(); }
  // MANUAL_BY_TOPIC liveliness: this writer's logic is alive (a write asserts it too). No-op for a writer whose
  // profile has another liveliness kind (Fast DDS would log an error for each call).
  void assert_liveliness() {
    if (manual_by_topic_) writer_->assert_liveliness();
  }
  int matched() const { return matched_.load(); }
  // The participants (by GUID prefix) of the readers matched now: with PeerAuthentication::name_of, who they are.
  std::set<eprosima::fastrtps::rtps::GuidPrefix_t> matched_reader_participants() const {
    std::lock_guard lock(matched_readers_mutex_);
    std::set<eprosima::fastrtps::rtps::GuidPrefix_t> out;
    for (const auto& guid : matched_readers_) out.insert(guid.guidPrefix);
    return out;
  }
  // Waits until at least `count` readers matched (discovery is not instant: docs/design.md §15).
  bool wait_for_readers(int count, std::chrono::milliseconds timeout) const {
    const auto until = std::chrono::steady_clock::now() + timeout;
    while (matched_.load() < count) {
      if (std::chrono::steady_clock::now() > until) return false;
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return true;
  }
  // Blocks until every matched reliable reader acknowledged every sample written so far (false on timeout): a
  // writer that must not overwrite unacknowledged samples in its KEEP_LAST history paces itself with this.
  bool wait_for_acknowledgments(std::chrono::milliseconds timeout) {
    eprosima::fastrtps::Duration_t d(static_cast<std::int32_t>(timeout.count() / 1000),
                                     static_cast<std::uint32_t>((timeout.count() % 1000) * 1000000));
    return writer_->wait_for_acknowledgments(d) == ReturnCode::RETCODE_OK;
  }
  // KEEP_LAST depth of this writer's history (its profile's): how many samples a late or slow reader can still get.
  std::int32_t history_depth() const { return writer_->get_qos().history().depth; }
  std::uint64_t written() const { return written_; }
  std::uint64_t failed() const { return failed_; }
  const std::string& topic_name() const { return name_; }

 private:
  void on_publication_matched(fdds::DataWriter*, const fdds::PublicationMatchedStatus& info) override {
    matched_.store(info.current_count);
    const auto reader = eprosima::fastrtps::rtps::iHandle2GUID(info.last_subscription_handle);
    std::lock_guard lock(matched_readers_mutex_);
    if (info.current_count_change > 0) matched_readers_.insert(reader);
    if (info.current_count_change < 0) matched_readers_.erase(reader);
  }
  eprosima::fastrtps::rtps::InstanceHandle_t key_of(T& sample) {
    eprosima::fastrtps::rtps::InstanceHandle_t handle;
    type_.getKey(&sample, &handle, false);
    return handle;
  }
  Bus& bus_;
  std::string name_;
  fdds::DataWriter* writer_ = nullptr;
  PubSubType type_;
  bool keyed_ = false;
  std::set<eprosima::fastrtps::rtps::InstanceHandle_t> registered_;
  bool manual_by_topic_ = false;
  std::atomic<int> matched_{0};
  mutable std::mutex matched_readers_mutex_;
  std::set<eprosima::fastrtps::rtps::GUID_t> matched_readers_;
  std::uint64_t written_ = 0, failed_ = 0;
};

// Whether every participant named in `names` has a reader matched to `writer`: secured, by the names of the
// authenticated peers behind the matched readers (so a reader of another participant, e.g. the recorder, does not
// stand in for one that has not matched yet); insecure, nobody is named and at least `insecure_count` must match.
template <typename W>
bool readers_matched(const Bus& bus, const W& writer, const std::set<std::string>& names, std::size_t insecure_count) {
  if (const auto* peers = bus.peer_authentication()) {
    std::set<std::string> matched;
    for (const auto& prefix : writer.matched_reader_participants()) matched.insert(peers->name_of(prefix));
    return std::includes(matched.begin(), matched.end(), names.begin(), names.end());
  }
  return static_cast<std::size_t>(writer.matched()) >= insecure_count;
}

// `services` and those of `observers` that are on the domain (secured: discovered and not refused; insecure: all of
// them, since nobody can be told apart): the participants whose readers a volatile sample must wait for. An
// observer that does not run (no recorder in this graph) costs no wait.
inline std::set<std::string> readers_to_wait_for(const Bus& bus, std::set<std::string> services, const std::set<std::string>& observers) {
  if (const auto* peers = bus.peer_authentication()) {
    const auto present = peers->present();
    for (const auto& o : observers)
      if (present.contains(o)) services.insert(o);
    return services;
  }
  services.insert(observers.begin(), observers.end());
  return services;
}

// Waits until every one of `services`, and of `observers` on the domain (readers_to_wait_for, re-evaluated as peers
// are discovered), has a reader matched to `writer`, and the set of participants to wait for has not changed for
// `settle` (a new participant discovers its peers one by one: under load an observer's announcement can come after
// every service has matched, and a volatile sample written then is missing from the recording); or until the number
// of matched readers has not changed for `stable_for` (a reader that does not come: a service is down); or at most
// `bound`. Returns whether all matched. For a writer of volatile samples read by several participants, each matching
// on its own handshake: written too early, a sample is lost for the reader that had not matched yet.
template <typename W>
bool wait_for_named_readers(const Bus& bus, const W& writer, const std::set<std::string>& services,
                            const std::set<std::string>& observers, std::chrono::milliseconds stable_for,
                            std::chrono::milliseconds bound, std::chrono::milliseconds settle = std::chrono::milliseconds(250)) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  auto wanted = readers_to_wait_for(bus, services, observers);
  auto wanted_since = start, stable_since = start;
  int matched = writer.matched();
  for (;;) {
    const auto now = Clock::now();
    if (auto w = readers_to_wait_for(bus, services, observers); w != wanted) wanted = std::move(w), wanted_since = now;
    const bool all = readers_matched(bus, writer, wanted, wanted.size());
    if (all && now - wanted_since >= settle) return true;
    if ((!all && now - stable_since >= stable_for) || now - start >= bound) return all;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    if (writer.matched() != matched) {
      matched = writer.matched();
      stable_since = Clock::now();
    }
  }
}

// An opaque 64-bit key of a writer (FNV-1a of the 16 bytes of its GUID, as a publication handle carries it): what
// SampleInfo::publication_handle and a liveliness change's last_publication_handle both reduce to.
inline std::uint64_t writer_key(const eprosima::fastrtps::rtps::InstanceHandle_t& handle) {
  std::uint64_t h = 1469598103934665603ULL;
  for (std::size_t i = 0; i < 16; ++i) {
    h ^= static_cast<std::uint8_t>(handle.value[i]);
    h *= 1099511628211ULL;
  }
  return h;
}

// Liveliness of the writers a reader is matched with (docs/design.md §2: the ground sees a dead service in ~1 s).
struct LivelinessChange {
  int alive_count;
  int not_alive_count;
  int alive_count_change;
  std::string last_writer;  // key of the writer whose liveliness changed (matches handle_key of SampleInfo)
  std::uint64_t last_writer_key;  // the same writer as writer_key()
};

// A printable key of a writer's instance handle, to relate liveliness changes to samples.
inline std::string handle_key(const eprosima::fastrtps::rtps::InstanceHandle_t& h) {
  std::string key;
  for (int i = 0; i < 16; ++i) key += std::to_string(static_cast<int>(h.value[i])) + ".";
  return key;
}

// What a reader may do beyond its profile (the flight recorder's needs; a service uses neither).
struct ReaderExtras {
  // > 0: the profile's QoS with a KEEP_ALL history of this many samples instead of its KEEP_LAST depth, for a reader
  // that must keep every sample through a burst its callback has not taken yet. A reliable sample that finds the
  // history full is not acknowledged, so the writer sends it again later instead of the reader dropping it.
  std::int32_t backlog_samples = 0;
  // Called (on a DDS thread) for a sample without data: an instance unregistered or disposed by its writer. It
  // carries a sequence number of the writer like a data sample, so a reader counting the writer's sequence needs it.
  std::function<void(const fdds::SampleInfo&)> on_no_data;
};

// Typed reader with its topic's reader profile. Callbacks run on a DDS thread: hand work to the service's
// own thread (EventQueue) rather than computing in them.
template <typename T, typename PubSubType>
class Reader : private fdds::DataReaderListener {
 public:
  using OnSample = std::function<void(const T&, const fdds::SampleInfo&)>;
  using OnLiveliness = std::function<void(const LivelinessChange&)>;

  Reader(Bus& bus, const TopicSpec& spec, OnSample on_sample, OnLiveliness on_liveliness = {}, ReaderExtras extras = {})
      : bus_(bus),
        name_(spec.name),
        on_sample_(std::move(on_sample)),
        on_liveliness_(std::move(on_liveliness)),
        on_no_data_(std::move(extras.on_no_data)) {
    const std::int32_t backlog_samples = extras.backlog_samples;
    const std::string profile = "r." + std::string(spec.profile);
    const auto mask = fdds::StatusMask::data_available() << fdds::StatusMask::subscription_matched()
                                                         << fdds::StatusMask::liveliness_changed()
                                                         << fdds::StatusMask::requested_deadline_missed();
    fdds::Topic* topic = bus.topic<PubSubType>(spec);
    if (backlog_samples > 0) {
      fdds::DataReaderQos qos;
      if (bus.subscriber()->get_datareader_qos_from_profile(profile, qos) != ReturnCode::RETCODE_OK)
        throw BusError("no reader profile " + profile + " for " + name_);
      qos.history().kind = fdds::KEEP_ALL_HISTORY_QOS;
      qos.resource_limits().max_samples = backlog_samples;
      qos.resource_limits().max_samples_per_instance = backlog_samples;
      qos.resource_limits().allocated_samples = std::min<std::int32_t>(backlog_samples, 1000);
      reader_ = bus.subscriber()->create_datareader(topic, qos, this, mask);
    } else {
      reader_ = bus.subscriber()->create_datareader_with_profile(topic, profile, this, mask);
    }
    if (!reader_) throw BusError("cannot create reader for " + name_ + " (profile " + profile + ")");
  }
  ~Reader() override { bus_.subscriber()->delete_datareader(reader_); }
  Reader(const Reader&) = delete;
  Reader& operator=(const Reader&) = delete;

  int matched() const { return matched_.load(); }
  std::uint64_t received() const { return received_.load(); }
  // Deadline periods (the topic's deadline QoS) in which no sample arrived from a matched writer.
  std::uint64_t deadline_misses() const { return deadline_misses_.load(); }
  bool wait_for_writers(int count, std::chrono::milliseconds timeout) const {
    const auto until = std::chrono::steady_clock::now() + timeout;
    while (matched_.load() < count) {
      if (std::chrono::steady_clock::now() > until) return false;
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return true;
  }

 private:
  void on_data_available(fdds::DataReader* reader) override {
    T sample;
    fdds::SampleInfo info;
    while (reader->take_next_sample(&sample, &info) == ReturnCode::RETCODE_OK) {
      if (!info.valid_data) {
        if (on_no_data_) on_no_data_(info);
        continue;
      }
      ++received_;
      if (on_sample_) on_sample_(sample, info);
    }
  }
  void on_subscription_matched(fdds::DataReader*, const fdds::SubscriptionMatchedStatus& info) override {
    matched_.store(info.current_count);
  }
  void on_requested_deadline_missed(fdds::DataReader*, const fdds::RequestedDeadlineMissedStatus& status) override {
    deadline_misses_.store(static_cast<std::uint64_t>(status.total_count));
  }
  void on_liveliness_changed(fdds::DataReader*, const fdds::LivelinessChangedStatus& status) override {
    if (on_liveliness_)
      on_liveliness_({status.alive_count, status.not_alive_count, status.alive_count_change,
                      handle_key(status.last_publication_handle), writer_key(status.last_publication_handle)});
  }
  Bus& bus_;
  std::string name_;
  OnSample on_sample_;
  OnLiveliness on_liveliness_;
  std::function<void(const fdds::SampleInfo&)> on_no_data_;
  fdds::DataReader* reader_ = nullptr;
  std::atomic<int> matched_{0};
  std::atomic<std::uint64_t> received_{0};
  std::atomic<std::uint64_t> deadline_misses_{0};
};

}  // namespace gnc::bus
