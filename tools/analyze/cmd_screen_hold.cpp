// `screen-hold`: SSV screening of an LVLH attitude hold over a beta sweep (synthetic geometry of docs/design.md §7,
// starting at orbit noon). The physics reference for the maneuver screenings: in a hold the sun moves at
// n cos β in the body frame, so high |β| fails the rate test even without maneuvering.
#include <cmath>
#include <iostream>

#include "cli_error.hpp"
#include "commands.hpp"
#include "ephemeris/ephemeris_model.hpp"
#include "frames/attitude_arg.hpp"
#include "ssv_output.hpp"
#include "table.hpp"
#include "thermal/ssv_batch.hpp"
#include "trajectory/csv.hpp"
#include "trajectory/kinematic.hpp"
#include "trajectory/sun_samples.hpp"

namespace gnc::analyze {
namespace {

struct ScreenArgs {
  std::string attitude = "+XVV";
  double beta_min = -75.0, beta_max = 75.0, step = 5.0, duration_min = 93.0, dt_s = 5.0;
  std::string trajectory_out;
  double trajectory_beta = 0.0;
};

void run(GlobalOptions& global, const ScreenArgs& a, const CLI::App& sub) {
  if (a.beta_max < a.beta_min) throw InputError("--beta-max must not be below --beta-min");
  const auto& cfg = global.config();
  const frames::AttitudeTarget target = frames::parse_attitude(a.attitude);
  const auto profile = trajectory::lvlh_hold(target.q_B_L());
  struct Row { double beta_deg; thermal::SsvReport report; double hold_rate; };
  std::vector<Row> rows;
  const auto count = static_cast<long long>(std::floor((a.beta_max - a.beta_min) / a.step + 1e-9));
  for (long long k = 0; k <= count; ++k) {
    const double beta_deg = a.beta_min + static_cast<double>(k) * a.step;
    const auto model = ephem::EphemerisModel::synthetic_beta(math::deg_to_rad(beta_deg), cfg.orbit);
    const auto traj = trajectory::sample_profile(model, profile, 0.0, a.duration_min * 60.0, a.dt_s);
    const double n_deg_per_min = math::rad_to_deg(model.orbit().mean_motion_rad_per_s()) * 60.0;
    rows.push_back({beta_deg, thermal::evaluate_ssv(trajectory::sun_samples(traj), cfg.thermal),
                    n_deg_per_min * std::cos(math::deg_to_rad(beta_deg))});
  }
  if (sub.count("--trajectory-out")) {
    const auto model = ephem::EphemerisModel::synthetic_beta(math::deg_to_rad(a.trajectory_beta), cfg.orbit);
    trajectory::write_csv_file(a.trajectory_out, trajectory::sample_profile(model, profile, 0.0, a.duration_min * 60.0, a.dt_s));
  }
  if (global.json) {
    nlohmann::json out = nlohmann::json::array();
    for (const Row& r : rows) {
      nlohmann::json j = ssv_json(r.report, cfg.thermal);
      j["beta_deg"] = r.beta_deg;
      j["hold_sun_rate_n_cos_beta_deg_per_min"] = r.hold_rate;
      out.push_back(j);
    }
    print_json({{"attitude", target.text}, {"duration_min", a.duration_min}, {"dt_s", a.dt_s}, {"start", "orbit-noon"}, {"betas", out}});
    return;
  }
  std::cout << "SSV screening of an LVLH hold at " << target.text << ", " << fixed(a.duration_min, 0)
            << " min from orbit noon, sampled every " << fixed(a.dt_s, 1) << " s\n"
            << "(rate test: sunlit 20-min average < " << fixed(cfg.thermal.min_avg_rate_deg_per_min, 2)
            << " deg/min; dwell test: >= " << fixed(cfg.thermal.dwell_limit_min, 0) << " min within "
            << fixed(cfg.thermal.cone_half_angle_deg, 1) << " deg of one body direction)\n\n";
  Table table({"β deg", "n·cosβ deg/min", "min 20-min avg", "rate SSV", "max dwell min", "dwell SSV", "sunlit windows"});
  for (const Row& r : rows)
    table.add_row({fixed(r.beta_deg, 1), fixed(r.hold_rate, 3),
                   r.report.min_forward_avg_rate_deg_per_min ? fixed(*r.report.min_forward_avg_rate_deg_per_min, 3) : "-",
                   yes_no(r.report.rate_ssv), fixed(r.report.max_cone_dwell_min, 1), yes_no(r.report.dwell_ssv),
                   std::to_string(r.report.sunlit_windows)});
  table.print(std::cout);
}

}  // namespace

void add_screen_hold_command(CLI::App& app, GlobalOptions& global) {
  auto args = std::make_shared<ScreenArgs>();
  CLI::App* sub = app.add_subcommand("screen-hold", "SSV screening of an LVLH attitude hold over a beta sweep");
  sub->add_option("--attitude", args->attitude, "Held attitude: +XVV, -XVV or ypr:Y,P,R")->capture_default_str();
  add_number(sub, "--beta-min", args->beta_min, -90.0, 90.0, "First beta, deg (default -75)");
  add_number(sub, "--beta-max", args->beta_max, -90.0, 90.0, "Last beta, deg (default 75)");
  add_number(sub, "--step", args->step, 0.1, 90.0, "Beta step, deg (default 5)");
  add_number(sub, "--duration-min", args->duration_min, 1.0, 1440.0, "Hold duration, min (default 93)");
  add_number(sub, "--dt-s", args->dt_s, 0.01, 60.0, "Sample step, s (default 5)");
  sub->add_option("--trajectory-out", args->trajectory_out, "Also write the hold trajectory CSV (at --trajectory-beta)");
  add_number(sub, "--trajectory-beta", args->trajectory_beta, -90.0, 90.0, "Beta of the written trajectory, deg (default 0)");
  sub->callback([&global, args, sub] { run(global, *args, *sub); });
}

}  // namespace gnc::analyze
