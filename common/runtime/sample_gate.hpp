#pragma once
// What every reader of the runtime does with a sample before the logic thread may see it (docs/security.md):
// the field checks of its type (bus::check, which also renormalises quaternions within 1e-6) and, for a tick
// stream, the stream's tick order. A refused sample is counted by topic and reason, logged at the 1st, 10th,
// 100th, ... of its kind, and dropped: it never reaches a model. Runs on DDS threads (one gate per reader).
#include <atomic>
#include <cmath>
#include <memory>
#include <mutex>
#include <string>
#include <algorithm>
#include <type_traits>

#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include "bus/bus.hpp"
#include "bus/sample_checks.hpp"
#include "runtime/refusals.hpp"
#include "runtime/service_log.hpp"

namespace gnc::runtime {

// Types whose every field is checked on arrival. Commands and requests are not: they are answered (REJECTED with
// the reason) by the code that owns them, never dropped in silence.
template <typename T>
concept CheckedOnArrival = requires(T& sample) { bus::check(sample); };

// The graph's control rate as this process knows it (0 until known): the ephemeris sets its own, every other
// service learns it from the first ephemeris/state sample admitted. With it, the time stamp of every tick stream
// is checked against its tick (t = k / rate), not only the clock's own.
using SharedControlRate = std::shared_ptr<std::atomic<double>>;

// How far an answer's time stamp may be from k / rate: services stamp the time of the tick they answer, computed
// as the clock did or accumulated in steps of 1 / rate (rounding ~1e-12 relative), far below this.
constexpr double kTickTimeTolerance = 1e-6;

template <typename T>
class SampleGate {
 public:
  SampleGate(RefusalCounts& counts, const ServiceLog& log, std::string topic, SharedControlRate control_rate_hz)
      : counts_(counts), log_(log), topic_(std::move(topic)), control_rate_hz_(std::move(control_rate_hz)) {}

  const std::string& topic() const { return topic_; }

  // True when `sample` may go to the logic thread (possibly renormalised in place).
  bool admit(T& sample, const eprosima::fastdds::dds::SampleInfo& info) {
    bus::Refusal why;
    if constexpr (CheckedOnArrival<T>) why = bus::check(sample);
    if constexpr (bus::is_tick_stream<T>) {
      if constexpr (!std::is_same_v<T, gnc::EphemerisState>) {
        if (const double rate = control_rate_hz_->load(); !why && rate > 0.0) {
          const double t = sample.header().stamp().t_s();
          if (std::abs(t - double(sample.header().stamp().tick()) / rate) > kTickTimeTolerance * std::max(1.0, t))
            why = "time does not match the tick";
        }
      }
      if (!why) {
        std::lock_guard lock(mutex_);
        why = order_.admit(bus::writer_key(info.publication_handle), sample.header().stamp().tick());
      }
      if constexpr (std::is_same_v<T, gnc::EphemerisState>) {
        if (!why) control_rate_hz_->store(sample.control_rate_hz());  // checked: finite, in (0, 1000]
      }
    }
    if (!why) return true;
    refuse(*why);
    return false;
  }

  // A matched writer lost its liveliness (alive_count went down): it can no longer hold the stream's order.
  void on_liveliness(int alive_count_change, std::uint64_t writer) {
    if (alive_count_change >= 0) return;
    std::lock_guard lock(mutex_);
    order_.release(writer);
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
  SharedControlRate control_rate_hz_;
  std::mutex mutex_;  // a reader's listener may be called from more than one receive thread
  bus::TickOrder order_;
};

}  // namespace gnc::runtime
