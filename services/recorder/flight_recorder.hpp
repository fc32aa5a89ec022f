#pragma once
// gnc-record: the flight recorder (docs/recording.md). Reads every topic of the bus and stores every sample it
// receives -- its CDR bytes, topic, type, writer (GUID, authenticated participant, sequence number), sim time and
// reception time -- in an SQLite recording (common/recording). It judges nothing: a forged sample is kept with the
// participant that sent it. A gap in a writer's sequence numbers is a sample lost before it reached the recorder:
// counted, logged and put on health (DEGRADED) and in the recording's metadata, never hidden.
//
// Topics: in every topic of the topology; out system/health.
// Samples go from the DDS threads to the logic thread as they arrive; the logic thread encodes and stores them and
// commits every 200 ms, so a kill -9 loses at most the last 200 ms (the recorder restarted with --append continues
// the same file, skipping what its writers resend from their history). After each commit its health (5 Hz) carries
// the sim time of the clock's newest committed tick: in lockstep the clock waits when it is that many ticks ahead
// (deploy/graph/topology.json, lockstep.paced_by), so a recorder slower than the graph slows the graph instead of
// losing samples.
#include <chrono>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "bus/bus.hpp"
#include "recording/recording.hpp"
#include "runtime/service_runtime.hpp"

namespace gnc::services {

struct RecorderOptions {
  std::string out_path;
  bool append = false;
  std::chrono::milliseconds commit_period{200};
  // KEEP_ALL backlog of the per-tick readers: samples DDS keeps for the recorder while its logic thread is busy.
  std::int32_t per_tick_backlog_samples = 20000;
};

class FlightRecorder {
 public:
  FlightRecorder(runtime::ServiceRuntime& rt, RecorderOptions options);
  int run();

 private:
  template <typename T, typename PubSubType>
  void record_topic(const bus::TopicSpec& spec, bool per_tick);
  std::string participant_of(const eprosima::fastrtps::rtps::GuidPrefix_t& prefix);
  // Records `seq` as the writer's newest; false for one already recorded. A jump counts the numbers skipped as missed.
  bool advance_sequence(const std::string& guid, std::uint64_t seq, bool count_gaps, const std::string& topic,
                        const std::string& participant);
  void store(recording::Message&& m, bool count_gaps);
  void commit();
  std::string detail() const;

  runtime::ServiceRuntime& rt_;
  RecorderOptions options_;
  recording::Writer file_;
  std::vector<std::shared_ptr<void>> readers_;
  std::map<std::string, std::uint64_t> last_sequence_;  // by writer GUID
  std::uint64_t recorded_ = 0, missed_ = 0, resent_skipped_ = 0, gap_reports_ = 0;
  std::uint64_t committed_missed_ = 0, unstored_ = 0, committed_unstored_ = 0, before_start_ = 0, committed_before_start_ = 0;
  // The clock's newest sample stored, and the newest committed: the sim time on health is the committed one, which
  // the lockstep clock may not outrun by more than the topology's lockstep.paced_by ticks.
  std::optional<double> stored_clock_t_s_;
  std::uint64_t stored_clock_ticks_ = 0;
  std::chrono::steady_clock::time_point last_commit_ = std::chrono::steady_clock::now();
  std::chrono::steady_clock::time_point started_ = std::chrono::steady_clock::now();
};

}  // namespace gnc::services
