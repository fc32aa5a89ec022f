// Snapshot of the actuator simulator: a core restored from it (through the JSON text, as from a checkpoint)
// continues bit-identically to the original; malformed snapshots are refused with the core unchanged.
#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <functional>

#include "frames/euler.hpp"
#include "hold_reference.hpp"
#include "spacecraft/actuator_sim_snapshot.hpp"
#include "test_models.hpp"

using namespace gnc;
using namespace gnc::spacecraft;
using nlohmann::json;

namespace {

constexpr double kDt = 0.1;

bool same_bits(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }

template <class V>
bool same_bits(const V& a, const V& b) {
  for (int i = 0; i < a.size(); ++i)
    if (!same_bits(a[i], b[i])) return false;
  return true;
}

void expect_bit_identical(const ActuatorTick& a, const ActuatorTick& b, int k) {
  EXPECT_TRUE(same_bits(a.t_s, b.t_s)) << k;
  EXPECT_TRUE(same_bits(a.q_B_I.coeffs(), b.q_B_I.coeffs())) << k;
  EXPECT_TRUE(same_bits(a.q_B_L.coeffs(), b.q_B_L.coeffs())) << k;
  EXPECT_TRUE(same_bits(a.w_B, b.w_B)) << k;
  EXPECT_TRUE(same_bits(a.tau_cmd_B, b.tau_cmd_B)) << k;
  EXPECT_TRUE(same_bits(a.tau_applied_B, b.tau_applied_B)) << k;
  EXPECT_TRUE(same_bits(a.on_time_s, b.on_time_s)) << k;
  EXPECT_TRUE(same_bits(a.propellant_tick_kg, b.propellant_tick_kg)) << k;
  EXPECT_TRUE(same_bits(a.propellant_used_kg, b.propellant_used_kg)) << k;
  EXPECT_TRUE(same_bits(a.attitude_error_rad, b.attitude_error_rad)) << k;
  EXPECT_TRUE(same_bits(a.rate_error_rad_per_s, b.rate_error_rad_per_s)) << k;
  EXPECT_EQ(a.mode, b.mode) << k;
  EXPECT_EQ(a.safe_hold_reason, b.safe_hold_reason) << k;
  ASSERT_EQ(a.command_verdict.has_value(), b.command_verdict.has_value()) << k;
  if (a.command_verdict) {
    EXPECT_EQ(a.command_verdict->accepted, b.command_verdict->accepted) << k;
    EXPECT_EQ(a.command_verdict->reason, b.command_verdict->reason) << k;
  }
}

// A run that visits every kind of state: tracking a yaw ramp (thrusters firing), commands sent two ticks ahead
// (a non-empty queue), the planner silent (safe hold, latched attitude), tracking again.
struct Flight {
  SpacecraftModel model = test::iss_model();
  ephem::EphemerisModel eph = test::beta0_ephemeris();
  OrbitSampler orbit_at = orbit_sampler(eph);

  std::optional<AttitudeCommand> input(int k) const {
    const auto t_of = [](int i) { return i * kDt; };
    if (k < 200) return test::lvlh_hold_command(eph, model, frames::q_B_L_from_ypr({0.02 * k, 0.0, 0.0}), t_of(k));
    if (k < 260) return test::lvlh_hold_command(eph, model, frames::q_B_L_from_ypr({4.0, 0.0, 0.0}), t_of(k + 2));
    if (k < 300) return std::nullopt;
    return test::lvlh_hold_command(eph, model, frames::q_B_L_from_ypr({2.0, 0.5, 0.0}), t_of(k));
  }
  ActuatorSimCore fresh() const { return ActuatorSimCore(model); }
  ActuatorTick step(ActuatorSimCore& core, int k) const {
    return core.step(eph.at(core.state().t_s), orbit_at, input(k), kDt);
  }
  ActuatorSimCore started() const {
    ActuatorSimCore core = fresh();
    const AttitudeState s0 = lvlh_hold_state(eph.at(0.0), frames::q_B_L_from_ypr({-1.0, 0.3, 0.2}));
    core.reset(0.0, s0.q_B_I, s0.w_B);
    return core;
  }
};

void expect_resumes_exactly(int n, int m, const std::function<void(const ActuatorSimCore&)>& check_state_at_n) {
  const Flight run;
  ActuatorSimCore original = run.started();
  for (int k = 0; k < n; ++k) run.step(original, k);
  check_state_at_n(original);
  ActuatorSimCore restored = run.fresh();
  restore(restored, json::parse(snapshot(original).dump()));
  EXPECT_EQ(snapshot(restored), snapshot(original));
  for (int k = n; k < n + m; ++k) expect_bit_identical(run.step(original, k), run.step(restored, k), k);
  EXPECT_EQ(snapshot(restored).dump(), snapshot(original).dump());
}

}  // namespace

TEST(ActuatorSimSnapshot, ResumesBitIdenticallyWhileTracking) {
  expect_resumes_exactly(150, 200, [](const ActuatorSimCore& c) {
    ASSERT_EQ(c.state().mode, ActuatorMode::kTracking);
    ASSERT_GT(c.state().propellant_used_kg, 0.0);  // the thrusters have fired
  });
}

TEST(ActuatorSimSnapshot, ResumesBitIdenticallyWithQueuedCommands) {
  expect_resumes_exactly(230, 120, [](const ActuatorSimCore& c) {
    ASSERT_FALSE(c.queued_commands().empty());
    ASSERT_TRUE(c.latest_accepted_t_s());
    ASSERT_GT(*c.latest_accepted_t_s(), c.state().t_s);
  });
}

TEST(ActuatorSimSnapshot, ResumesBitIdenticallyInSafeHold) {
  expect_resumes_exactly(285, 100, [](const ActuatorSimCore& c) {
    ASSERT_EQ(c.state().mode, ActuatorMode::kSafeHold);
    ASSERT_TRUE(c.state().hold_q_B_L);
    ASSERT_NE(c.state().safe_hold_reason.find("command timeout"), std::string::npos);
  });
}

TEST(ActuatorSimSnapshot, ResumesBitIdenticallyRightAfterReset) {
  expect_resumes_exactly(0, 50, [](const ActuatorSimCore& c) {
    ASSERT_FALSE(c.latest_accepted_t_s());
    ASSERT_FALSE(c.state().active_command);
  });
}

TEST(ActuatorSimSnapshot, OtherSchemaOrVersionIsRefused) {
  const Flight run;
  ActuatorSimCore original = run.started();
  for (int k = 0; k < 10; ++k) run.step(original, k);
  json j = snapshot(original);
  ActuatorSimCore target = run.started();
  const json before = snapshot(target);
  json other = j;
  other["version"] = kActuatorSimSnapshotVersion + 1;
  try {
    restore(target, other);
    FAIL() << "version accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("version"), std::string::npos) << e.what();
  }
  other = j;
  other["schema"] = "gnc.thermal_monitor";
  EXPECT_THROW(restore(target, other), std::invalid_argument);
  EXPECT_THROW(restore(target, json::array()), std::invalid_argument);
  EXPECT_EQ(snapshot(target), before);
}

TEST(ActuatorSimSnapshot, EveryMissingKeyIsRefusedWithTheCoreUnchanged) {
  const Flight run;
  ActuatorSimCore original = run.started();
  for (int k = 0; k < 230; ++k) run.step(original, k);  // active and queued commands present
  const json j = snapshot(original);
  ActuatorSimCore target = run.started();
  const json before = snapshot(target);
  for (const auto& [key, value] : j.items()) {
    json broken = j;
    broken.erase(key);
    EXPECT_THROW(restore(target, broken), std::invalid_argument) << key;
  }
  for (const char* key : {"t_s", "q_B_I", "w_B", "wdot_B", "tau_ff_B"}) {
    json broken = j;
    broken["queued_commands"][0].erase(key);
    EXPECT_THROW(restore(target, broken), std::invalid_argument) << "queued " << key;
    broken = j;
    broken["active_command"].erase(key);
    EXPECT_THROW(restore(target, broken), std::invalid_argument) << "active " << key;
  }
  EXPECT_EQ(snapshot(target), before);
}

TEST(ActuatorSimSnapshot, ImpossibleStatesAreRefusedWithAReason) {
  const Flight run;
  ActuatorSimCore original = run.started();
  for (int k = 0; k < 230; ++k) run.step(original, k);
  const json j = snapshot(original);
  ActuatorSimCore target = run.started();
  const json before = snapshot(target);
  const auto refused = [&](json broken, const std::string& reason) {
    try {
      restore(target, broken);
      ADD_FAILURE() << "accepted: " << reason;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(reason), std::string::npos) << e.what();
    }
  };
  json b = j;
  b["q_B_I"] = {1.0, 0.1, 0.0, 0.0};
  refused(b, "unit quaternion");
  b = j;
  b["t_s"] = "soon";
  refused(b, "not a number");
  b = j;
  b["mode"] = "CRUISE";
  refused(b, "unknown mode");
  b = j;
  b["active_command"] = nullptr;
  refused(b, "TRACKING without an active command");
  b = j;
  b["propellant_used_kg"] = -1.0;
  refused(b, "propellant");
  b = j;
  b["queued_commands"].push_back(j["queued_commands"][0]);
  refused(b, "out of time order");
  b = j;
  b["latest_accepted_t_s"] = nullptr;
  refused(b, "latest accepted");
  b = j;
  b["w_B"] = {0.0, 1.0};
  refused(b, "3 numbers");
  EXPECT_EQ(snapshot(target), before);
}
