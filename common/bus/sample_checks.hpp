#pragma once
// Defence in depth against authorised but buggy (or hostile) peers: what a flight-stream sample must satisfy before
// any model sees it. Access control decides who may write a topic; these checks decide whether what was written
// can be used. Every check returns the reason a sample is refused (a short, fixed phrase: readers count refusals by
// it on system/health) or nothing; it never throws and never reads anything but the sample.
//
// Quaternions are unit within 1e-6 or refused; within the tolerance they are renormalised in place, so a model
// never integrates a norm error. Time stamps are finite, non-negative and consistent with the tick at the sample's
// control rate; ticks stay below 2^53 (exact as doubles, so t = k / rate holds).
#include <cstdint>
#include <optional>
#include <string_view>
#include <type_traits>

#include "bus/text.hpp"
#include "gnc_attitude.h"
#include "gnc_ephemeris.h"
#include "gnc_ground.h"
#include "gnc_plan.h"
#include "gnc_thermal.h"

namespace gnc::bus {

using Refusal = std::optional<std::string_view>;

// The largest tick a stream may carry: beyond it t = k / rate is no longer exact in a double.
constexpr std::uint64_t kMaxTick = std::uint64_t{1} << 53;
// How far a unit quaternion's norm may be from 1 and still be renormalised.
constexpr double kUnitTolerance = 1e-6;

// The flight streams and the plan: refused on arrival, counted, never seen by a model.
Refusal check(gnc::EphemerisState& sample);
Refusal check(gnc::AttitudeCommand& sample);
Refusal check(gnc::AttitudeState& sample);
Refusal check(gnc::ThermalStatus& sample);
Refusal check(gnc::ManeuverPlan& sample);

// The fields every ground command must have right whatever its kind (the kind's own fields are its handler's
// business): a non-empty UTF-8 id, a kind in range, UTF-8 text, finite numbers. A command is answered, not
// dropped: its receiver acks REJECTED with this reason.
Refusal check_command(const gnc::GroundCommand& command);

// The streams whose samples are control ticks (header.stamp.tick counts the clock's periods).
template <typename T>
constexpr bool is_tick_stream = std::is_same_v<T, gnc::EphemerisState> || std::is_same_v<T, gnc::AttitudeCommand> ||
                                std::is_same_v<T, gnc::AttitudeState> || std::is_same_v<T, gnc::ThermalStatus>;

// The order of one tick stream as a consumer follows it (ephemeris/state, attitude/command, attitude/state,
// thermal/status), whoever writes it: ticks never go backwards (the newest may come again: a restarted clock
// publishes its last tick again, a restarted peer answers again) and never jump more than `max_step_ticks` control
// periods ahead. One sample out of line never moves the stream; a refused jump followed by its successor from the
// same writer is a stream that really moved on (samples lost to a full history, a clock restarted far ahead), and
// that successor is admitted -- if that writer owns the stream (wrote its newest tick) or the owner was lost
// (release()): another writer, buggy or hostile, can never drag the stream away from a live owner by repeating a
// jump. Writers are told apart by an opaque key (bus::writer_key of the DDS publication handle).
class TickOrder {
 public:
  explicit TickOrder(std::uint64_t max_step_ticks = 10) : max_step_ticks_(max_step_ticks) {}

  // Admits the sample and remembers its tick, or refuses it with the reason.
  Refusal admit(std::uint64_t writer_key, std::uint64_t tick);
  // The writer's liveliness was lost (it died, hung or left): if it owned the stream, another may resynchronise it.
  void release(std::uint64_t writer_key);
  std::optional<std::uint64_t> newest() const { return newest_; }

 private:
  std::uint64_t max_step_ticks_;
  std::optional<std::uint64_t> newest_;
  std::uint64_t owner_ = 0;  // the writer of newest_
  bool owner_lost_ = false;
  struct Jump {
    std::uint64_t writer_key;
    std::uint64_t tick;
  };
  std::optional<Jump> refused_jump_;  // the last forward jump refused, a candidate for a resynchronisation
};

}  // namespace gnc::bus
