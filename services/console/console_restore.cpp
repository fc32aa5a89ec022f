#include "console_restore.hpp"

#include <ctime>
#include <optional>

#include "bus/topics.hpp"
#include "ground_format/format.hpp"
#include "gnc_attitude.h"
#include "gnc_ground.h"
#include "gnc_plan.h"
#include "gnc_thermal.h"
#include "recording/cdr_decode.hpp"
#include "recording/recording.hpp"

namespace gnc::services {
namespace {

// The recorder keeps every sample as it came, forged ones too: the view takes a stream only from the participant that
// owns it (on an insecure bus, where no participant is known, from whoever wrote it).
bool from_owner(const recording::Message& m, const char* owner) {
  return m.writer_participant.empty() || m.writer_participant == owner;
}

}  // namespace

RestoredCounts restore_from_recording(console::ConsoleModel& model, const std::string& path) {
  recording::Reader rec(path);
  RestoredCounts n;
  const auto each = [&](const bus::TopicSpec& spec, const std::function<void(const recording::Message&)>& f) {
    rec.for_each(std::string(spec.name), [&](const recording::Message& m) {
      try {
        f(m);
      } catch (const std::exception&) {
        // a sample that does not decode (a forged one the recorder kept as it came) shows nothing
      }
    });
  };
  each(bus::kGroundCommand, [&](const recording::Message& m) {
    model.on_command(recording::decode_cdr<gnc::GroundCommand>(m.data), m.writer_participant, ground::iso_utc(m.receive_time_ns));
    ++n.commands;
  });
  each(bus::kGroundAck, [&](const recording::Message& m) {
    model.on_ack(recording::decode_cdr<gnc::CommandAck>(m.data));
    ++n.acks;
  });
  each(bus::kThermalAlarm, [&](const recording::Message& m) {
    if (!from_owner(m, "gnc-thermal-monitor")) return;
    model.on_alarm(recording::decode_cdr<gnc::SsvAlarm>(m.data));
    ++n.alarms;
  });
  // Only the latest plan is the maneuver the page shows; then the attitudes, for its propellant at the start.
  std::optional<gnc::ManeuverPlan> plan;
  each(bus::kPlanManeuver, [&](const recording::Message& m) {
    if (!from_owner(m, "gnc-attitude-planner")) return;
    plan = recording::decode_cdr<gnc::ManeuverPlan>(m.data);
    ++n.plans;
  });
  if (plan) {
    model.on_plan(*plan);
    each(bus::kAttitudeState, [&](const recording::Message& m) {
      if (m.sim_time_s <= plan->start_t_s() + 1.0 && from_owner(m, "gnc-actuator-sim")) {
        model.on_attitude(recording::decode_cdr<gnc::AttitudeState>(m.data));
        ++n.attitudes;
      }
    });
  }
  each(bus::kThermalStatus, [&](const recording::Message& m) {
    if (!from_owner(m, "gnc-thermal-monitor")) return;
    model.on_thermal(recording::decode_cdr<gnc::ThermalStatus>(m.data), 0.0);
    ++n.statuses;
  });
  return n;
}

}  // namespace gnc::services
