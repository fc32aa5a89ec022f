#pragma once
// What every reader of the runtime does with a sample before the logic thread may see it (docs/security.md):
// the field checks of its type (bus::check, which also renormalises quaternions within 1e-6) and, for a tick
// stream, the stream's tick order. A refused sample is counted by topic and reason, logged at the 1st, 10th,
// 100th, ... of its kind, and dropped: it never reaches a model. Runs on DDS threads (one gate per reader).
#include <mutex>
#include <string>
#include <type_traits>

#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include "bus/sample_checks.hpp"
#include "runtime/refusals.hpp"
#include "runtime/service_log.hpp"

namespace gnc::runtime {

// Types whose every field is checked on arrival. Commands and requests are not: they are answered (REJECTED with
// the reason) by the code that owns them, never dropped in silence.
template <typename T>
concept CheckedOnArrival = requires(T& sample) { bus::check(sample); };

template <typename T>
class SampleGate {
 public:
  SampleGate(RefusalCounts& counts, const ServiceLog& log, std::string topic)
      : counts_(counts), log_(log), topic_(std::move(topic)) {}

  const std::string& topic() const { return topic_; }

  // True when `sample` may go to the logic thread (possibly renormalised in place).
  bool admit(T& sample, const eprosima::fastdds::dds::SampleInfo& info) {
    bus::Refusal why;
    if constexpr (CheckedOnArrival<T>) why = bus::check(sample);
    if constexpr (bus::is_tick_stream<T>) {
      if (!why) {
        std::lock_guard lock(mutex_);
        why = order_.admit(bus::writer_key(info.publication_handle), sample.header().stamp().tick());
      }
    }
    if (!why) return true;
    refuse(*why);
    return false;
  }

  void refuse(std::string_view reason, std::string_view detail = {}) {
    if (counts_.count(topic_, reason))
      log_.warn("refused " + topic_ + " sample: " + std::string(reason) + (detail.empty() ? "" : " (" + std::string(detail) + ")") +
                " [1st/10th/100th/... of its kind logged; all counted on system/health]");
  }

 private:
  RefusalCounts& counts_;
  const ServiceLog& log_;
  std::string topic_;
  std::mutex mutex_;  // a reader's listener may be called from more than one receive thread
  bus::TickOrder order_;
};

}  // namespace gnc::runtime
