#include "flight_recorder.hpp"

#include <cmath>
#include <cstdio>

#include "bus/cdr_codec.hpp"
#include "bus/topic_types.hpp"

namespace gnc::services {
namespace {

std::string guid_hex(const eprosima::fastrtps::rtps::GUID_t& guid) {
  std::vector<std::uint8_t> bytes(guid.guidPrefix.value, guid.guidPrefix.value + 12);
  bytes.insert(bytes.end(), guid.entityId.value, guid.entityId.value + 4);
  return bus::to_hex(bytes);
}

std::int64_t receive_time_ns(const bus::fdds::SampleInfo& info) {
  const auto& t = info.reception_timestamp;
  if (t.seconds() > 0) return static_cast<std::int64_t>(t.seconds()) * 1'000'000'000 + t.nanosec();
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch()).count();
}

bool is_per_tick(const bus::TopicSpec& spec) {
  return spec.name == bus::kEphemerisState.name || spec.name == bus::kAttitudeCommand.name ||
         spec.name == bus::kAttitudeState.name || spec.name == bus::kThermalStatus.name;
}

}  // namespace

FlightRecorder::FlightRecorder(runtime::ServiceRuntime& rt, RecorderOptions options)
    : rt_(rt),
      options_(std::move(options)),
      file_(options_.out_path, options_.append ? recording::OpenMode::kAppend : recording::OpenMode::kCreate) {
  last_sequence_ = file_.last_sequences();
  // An appending recorder continues the file's count of samples missed (a kill -9 loses what was not committed).
  const auto meta = file_.metadata();
  const auto count_of = [&](const char* key) { return meta.count(key) ? std::stoull(meta.at(key)) : 0ULL; };
  missed_ = committed_missed_ = count_of("samples_missed");
  unstored_ = committed_unstored_ = count_of("samples_unstored");
  before_start_ = committed_before_start_ = count_of("samples_before_start");
  file_.set_metadata("recorder", "gnc-record");
  file_.set_metadata("domain_id", std::to_string(rt_.bus().domain_id()));
  file_.set_metadata("secured", rt_.bus().insecure() ? "false" : "true");
  if (!last_sequence_.empty())
    rt_.log().info("appending to " + options_.out_path + " (" + std::to_string(last_sequence_.size()) + " writers already recorded)");
  file_.commit();
  for (const auto& spec : bus::kAllTopics)
    bus::visit_topic(spec.name, [this]<typename T, typename PubSubType>(const bus::TopicSpec& s) {
      record_topic<T, PubSubType>(s, is_per_tick(s));
    });
}

template <typename T, typename PubSubType>
void FlightRecorder::record_topic(const bus::TopicSpec& spec, bool per_tick) {
  const std::string topic(spec.name), type = PubSubType().getName();
  // system/health is KEEP_LAST 1 by design (only the newest state matters): its gaps are not losses.
  const bool count_gaps = spec.name != bus::kSystemHealth.name;
  auto reader = rt_.unjudged_reader<T, PubSubType>(
      spec,
      [this, topic, type, count_gaps](const T& sample, const bus::fdds::SampleInfo& info) {
        recording::Message m;
        m.topic = topic;
        m.type = type;
        m.writer_guid = guid_hex(info.sample_identity.writer_guid());
        m.writer_participant = participant_of(info.sample_identity.writer_guid().guidPrefix);
        m.writer_sequence = static_cast<std::uint64_t>(info.sample_identity.sequence_number().to64long());
        m.sim_time_s = sample.header().stamp().t_s();
        m.tick = sample.header().stamp().tick();
        m.receive_time_ns = receive_time_ns(info);
        m.data = bus::encode_bytes<T, PubSubType>(sample);
        store(std::move(m), count_gaps);
      },
      [this, topic, count_gaps](const bus::fdds::SampleInfo& info) {
        // An unregistration or disposal: nothing to store, but it used one of the writer's sequence numbers.
        const auto& writer = info.sample_identity.writer_guid();
        advance_sequence(guid_hex(writer), static_cast<std::uint64_t>(info.sample_identity.sequence_number().to64long()),
                         count_gaps, topic, participant_of(writer.guidPrefix));
      },
      per_tick ? options_.per_tick_backlog_samples : 0);
  readers_.push_back(std::shared_ptr<void>(std::move(reader)));
}

std::string FlightRecorder::participant_of(const eprosima::fastrtps::rtps::GuidPrefix_t& prefix) {
  // Its own health is read back too; a peer's name is the one it authenticated with (unknown on an insecure bus).
  if (prefix == rt_.bus().participant()->guid().guidPrefix) return rt_.name();
  const auto* auth = rt_.bus().peer_authentication();
  return auth ? auth->name_of(prefix) : std::string();
}

bool FlightRecorder::advance_sequence(const std::string& guid, std::uint64_t seq, bool count_gaps, const std::string& topic,
                                      const std::string& participant) {
  auto& last = last_sequence_[guid];
  // A writer first heard at sequence s wrote s - 1 samples before this recording heard it: not lost by the recorder
  // (it may have joined a running graph) but not in the file either, so counted apart.
  if (count_gaps && last == 0 && seq > 1) before_start_ += seq - 1;
  if (last != 0 && seq <= last) {
    ++resent_skipped_;  // already recorded (a transient-local history resent after the recorder's restart)
    return false;
  }
  if (count_gaps && last != 0 && seq > last + 1) {
    const auto lost = seq - last - 1;
    missed_ += lost;
    if (gap_reports_++ < 20 || gap_reports_ % 100 == 0)
      rt_.log().warn(topic + " from " + (participant.empty() ? guid : participant) + ": " + std::to_string(lost) +
                     " samples never received (sequence " + std::to_string(last) + " -> " + std::to_string(seq) + "); " +
                     std::to_string(missed_) + " missed in all");
  }
  last = seq;
  return true;
}

void FlightRecorder::store(recording::Message&& m, bool count_gaps) {
  if (!advance_sequence(m.writer_guid, m.writer_sequence, count_gaps, m.topic, m.writer_participant)) return;
  try {
    file_.add(m);
  } catch (const recording::RecordingError& e) {
    // The sample is lost to the recording (a full disk, say): said and counted, and the recorder goes on.
    if (unstored_++ < 20 || unstored_ % 1000 == 0)
      rt_.log().warn(m.topic + ": sample not stored (" + std::to_string(unstored_) + " so far): " + e.what());
    return;
  }
  ++recorded_;
  ++rt_.counters().samples_in;
  // The clock's own ticks (secured: by its authenticated name, not a forger's; insecure nobody can be told apart).
  if (m.topic == bus::kEphemerisState.name && (m.writer_participant == "gnc-ephemeris" || rt_.bus().insecure()) &&
      std::isfinite(m.sim_time_s) && m.sim_time_s >= 0.0) {
    stored_clock_t_s_ = m.sim_time_s;
    ++stored_clock_ticks_;
  }
}

void FlightRecorder::commit() {
  if (missed_ != committed_missed_) {
    file_.set_metadata("samples_missed", std::to_string(missed_));
    committed_missed_ = missed_;
  }
  if (before_start_ != committed_before_start_) {
    file_.set_metadata("samples_before_start", std::to_string(before_start_));
    committed_before_start_ = before_start_;
  }
  if (unstored_ != committed_unstored_) {
    file_.set_metadata("samples_unstored", std::to_string(unstored_));
    committed_unstored_ = unstored_;
  }
  file_.commit();
  last_commit_ = std::chrono::steady_clock::now();
  if (stored_clock_t_s_) {
    rt_.set_sim_time(*stored_clock_t_s_);
    rt_.counters().ticks = stored_clock_ticks_;
  }
}

std::string FlightRecorder::detail() const {
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
  char rate[32];
  std::snprintf(rate, sizeof rate, "%.0f", wall_s > 0 ? static_cast<double>(recorded_) / wall_s : 0.0);
  return "recording " + options_.out_path + ": " + std::to_string(recorded_) + " samples (" + rate + "/s), " +
         std::to_string(missed_) + " missed, " + std::to_string(unstored_) + " not stored, " + std::to_string(resent_skipped_) +
         " resent skipped, " + std::to_string(before_start_) + " written before the writer was first heard";
}

int FlightRecorder::run() {
  rt_.set_health_period(options_.commit_period);
  runtime::ServiceRuntime::Loop loop;
  loop.after_events = [this] {
    if (std::chrono::steady_clock::now() - last_commit_ >= options_.commit_period) commit();
  };
  loop.state = [this] { return missed_ > 0 || unstored_ > 0 ? std::string("DEGRADED") : std::string("RUNNING"); };
  loop.detail = [this] { return detail(); };
  const int code = rt_.run(loop);
  // What already arrived is stored before the file closes.
  for (int i = 0; i < 100 && rt_.run_pending() > 0; ++i) {
  }
  commit();
  rt_.log().info("stopped: " + detail());
  return code;
}

}  // namespace gnc::services
