// gnc-analyze end to end: the docs/design.md §12 contract (JSON keys, CSV header) and bad-input handling
// (one clear line naming the file/line or option, exit code 2).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>

namespace {

struct CliRun {
  int exit_code;
  std::string out;  // stdout
  std::string err;  // stderr
};

CliRun run(const std::string& args) {
  const auto dir = std::filesystem::temp_directory_path();
  const std::string err_path = (dir / ("gnc_cli_err_" + std::to_string(::getpid()))).string();
  const std::string cmd = std::string(GNC_ANALYZE) + " " + args + " 2>" + err_path;
  FILE* pipe = ::popen(cmd.c_str(), "r");
  CliRun r{-1, "", ""};
  char buf[4096];
  std::size_t n = 0;
  while ((n = std::fread(buf, 1, sizeof buf, pipe)) > 0) r.out.append(buf, n);
  const int status = ::pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream e(err_path);
  r.err.assign(std::istreambuf_iterator<char>(e), {});
  std::filesystem::remove(err_path);
  return r;
}

nlohmann::json run_json(const std::string& args) {
  const CliRun r = run(args + " --json");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return nlohmann::json::parse(r.out);
}

std::string temp_file(const std::string& name, const std::string& body) {
  const auto path = std::filesystem::temp_directory_path() / ("gnc_cli_" + std::to_string(::getpid()) + "_" + name);
  std::ofstream(path) << body;
  return path.string();
}

void expect_rejected(const std::string& args, const std::string& must_contain) {
  const CliRun r = run(args);
  EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.err;
  EXPECT_NE(r.err.find(must_contain), std::string::npos) << args << "\nstderr: " << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "one line expected: " << r.err;
}

}  // namespace

TEST(AnalyzeCli, EphemerisContract) {
  const auto j = run_json("ephemeris --gamma-deg 90 --raan-deg 180");
  EXPECT_NEAR(j.at("beta_deg").get<double>(), 75.0, 1e-9);
  EXPECT_NEAR(j.at("beta_star_deg").get<double>(), 69.9, 0.05);
  EXPECT_EQ(j.at("eclipse_fraction").get<double>(), 0.0);
  EXPECT_EQ(j.at("sun_eci").size(), 3u);
  EXPECT_EQ(j.at("orbit_normal_eci").size(), 3u);
  const auto d = run_json("ephemeris --utc 2026-06-21T08:24:00Z --raan-deg 180");
  EXPECT_NEAR(d.at("gamma_deg").get<double>(), 90.0, 0.05);
  EXPECT_NEAR(d.at("beta_deg").get<double>(), 75.0, 0.01);
}

TEST(AnalyzeCli, BetaYearIsBoundedBySeventyFiveDegreesAndCycles) {
  // Seed Fig. 2: β swings between about ±75° (ε + i) with a period of about two months (Ω regresses
  // ~5°/day against the sun's ~1°/day).
  const std::string csv = temp_file("beta.csv", "");
  const auto j = run_json("beta-year --start-utc 2026-01-01 --days 365 --raan-deg 0 --csv " + csv);
  const auto& s = j.at("samples");
  ASSERT_EQ(s.size(), 366u);
  int sign_changes = 0;
  double max_abs = 0.0;
  for (std::size_t k = 0; k < s.size(); ++k) {
    const double b = s[k].at("beta_deg").get<double>();
    max_abs = std::max(max_abs, std::abs(b));
    if (k > 0 && (b > 0) != (s[k - 1].at("beta_deg").get<double>() > 0)) ++sign_changes;
  }
  EXPECT_LE(max_abs, 75.0 + 1e-9);
  EXPECT_GT(max_abs, 65.0);
  EXPECT_GE(sign_changes, 8);
  EXPECT_LE(sign_changes, 16);
  std::ifstream in(csv);
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header, "t_days,utc,gamma_deg,raan_deg,beta_deg,eclipse_fraction");
  std::filesystem::remove(csv);
}

TEST(AnalyzeCli, EclipseCurveClosedFormMatchesShadowTest) {
  const auto j = run_json("eclipse-curve --beta-min 0 --beta-max 80 --step 10");
  for (const auto& p : j.at("points"))
    EXPECT_NEAR(p.at("eclipse_fraction").get<double>(), p.at("eclipse_fraction_eq7").get<double>(), 2e-4);
  EXPECT_NEAR(j.at("points")[0].at("eclipse_fraction").get<double>(), 0.388, 5e-4);
}

TEST(AnalyzeCli, SsvOfAHoldTrajectory) {
  const std::string traj = temp_file("hold.csv", "");
  ASSERT_EQ(run("screen-hold --beta-min 0 --beta-max 0 --duration-min 80 --trajectory-out " + traj).exit_code, 0);
  const auto j = run_json("ssv --trajectory " + traj);
  for (const char* key : {"min_forward_avg_rate_deg_per_min", "rate_ssv", "ssv_windows", "max_cone_dwell_min",
                          "max_cone_dwell_dir_body", "axis_dwell_min", "dwell_ssv", "sunlit_windows"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_FALSE(j.at("rate_ssv").get<bool>());
  EXPECT_FALSE(j.at("dwell_ssv").get<bool>());
  EXPECT_NEAR(j.at("min_forward_avg_rate_deg_per_min").get<double>(), 3.876, 0.02);
  for (const char* axis : {"+X", "-X", "+Y", "-Y", "+Z", "-Z"}) EXPECT_TRUE(j.at("axis_dwell_min").contains(axis));
  std::filesystem::remove(traj);
}

TEST(AnalyzeCli, ScreenHoldFlagsHighBetaOnly) {
  const auto j = run_json("screen-hold --beta-min 0 --beta-max 75 --step 15");
  for (const auto& b : j.at("betas")) {
    const double beta = b.at("beta_deg").get<double>();
    // n cos β < 1.67 deg/min above ~64.5°.
    EXPECT_EQ(b.at("rate_ssv").get<bool>(), beta > 64.5) << beta;
  }
}

TEST(AnalyzeCli, BadInputGetsOneClearLineAndExitCode2) {
  const std::string good_row = "0,1,0,0,0,0,0,0,0,0,0,7e6,0,0,0,7.6e3,0,1,0,0,1\n";
  const std::string header = "t_s,q_w,q_x,q_y,q_z,w_x,w_y,w_z,tau_x,tau_y,tau_z,r_x,r_y,r_z,v_x,v_y,v_z,sun_x,sun_y,sun_z,sunlit\n";
  expect_rejected("ssv --trajectory /nonexistent/traj.csv", "/nonexistent/traj.csv: cannot open");
  const auto bad_header = temp_file("h.csv", "t,q_w\n" + good_row);
  expect_rejected("ssv --trajectory " + bad_header, bad_header + ":1: wrong header");
  const auto bad_cell = temp_file("c.csv", header + good_row + "10,1,0,0,0,0,0,0,0,0,0,7e6,0,0,0,7.6e3,0,1,0,oops,1\n");
  expect_rejected("ssv --trajectory " + bad_cell, bad_cell + ":3: column sun_z: 'oops' is not a number");
  const auto bad_q = temp_file("q.csv", header + good_row + "10,0.9,0,0,0,0,0,0,0,0,0,7e6,0,0,0,7.6e3,0,1,0,0,1\n");
  expect_rejected("ssv --trajectory " + bad_q, bad_q + ":3: quaternion");
  const auto bad_t = temp_file("t.csv", header + good_row + good_row);
  expect_rejected("ssv --trajectory " + bad_t, bad_t + ":3: t_s");
  expect_rejected("ephemeris --gamma-deg 1000 --raan-deg 0", "--gamma-deg");
  expect_rejected("ephemeris --gamma-deg nan --raan-deg 0", "not finite");
  expect_rejected("ephemeris --gamma-deg 10", "--raan-deg");
  expect_rejected("ephemeris --utc 2026-02-30 --raan-deg 0", "day out of range");
  expect_rejected("screen-hold --attitude sideways", "invalid attitude 'sideways'");
  expect_rejected("--config /nonexistent/iss.json config", "/nonexistent/iss.json: cannot open");
  const auto bad_cfg = temp_file("cfg.json", "{\"about\": 1}");
  expect_rejected("--config " + bad_cfg + " config", bad_cfg + ": about: must be a string");
  for (const auto& f : {bad_header, bad_cell, bad_q, bad_t, bad_cfg}) std::filesystem::remove(f);
}

// A rendezvous case with bad vehicle data: exit 2, one line naming the file and the field.
TEST(AnalyzeCli, RendezvousBadVehicleNamesTheField) {
  const std::string base = R"({"orbit": {"alt_km": 460}, "B": [1, 2, 3, 4], "points": [{"psi_rad": 10}, {"psi_rad": 7},
      {"psi_rad": 3}, {"psi_rad": 0.5}], "vehicle": )";
  for (const auto& [vehicle, field] : {std::pair{"{\"thrust_n\": 0}", "vehicle: thrust_n"},
                                       std::pair{"{\"mass_kg\": -20000}", "vehicle: mass_kg"},
                                       std::pair{"{\"isp_s\": 3000}", "vehicle: isp_s"}}) {
    const auto path = temp_file("vehicle.json", base + vehicle + "}");
    expect_rejected("rendezvous --case " + path, path + ": " + field);
    std::filesystem::remove(path);
  }
}

TEST(AnalyzeCli, HelpOnEverySubcommand) {
  for (const char* sub : {"config", "ephemeris", "beta-year", "eclipse-curve", "ssv", "screen-hold", "plan", "beta-sweep", "montecarlo"}) {
    const CliRun r = run(std::string(sub) + " --help");
    EXPECT_EQ(r.exit_code, 0) << sub;
    EXPECT_NE(r.out.find("Usage"), std::string::npos) << sub;
  }
}

// `plan` (docs/design.md §12): the OPM beats the eigenaxis, the closed-loop flight ends on −XVV, the trajectory CSV has the
// contract header and `ssv` reads it, and the JSON `model` block carries what a re-check needs.
TEST(AnalyzeCli, PlanOpmContract) {
  const std::string csv = (std::filesystem::temp_directory_path() / ("gnc_cli_plan_" + std::to_string(::getpid()) + ".csv")).string();
  const nlohmann::json j = run_json("plan --algorithm opm --from +XVV --to -XVV --duration-min 93 --start orbit-noon "
                                    "--beta-deg 0 --nodes 40 --no-mesh-check --trajectory-out " + csv);
  for (const char* key : {"status", "propellant_kg", "eigenaxis_propellant_kg", "solve_time_s", "iterations",
                          "min_sunlit_avg_rate_deg_per_min", "rate_ssv", "max_cone_dwell_min",
                          "final_attitude_error_deg", "model"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["status"], "Solve_Succeeded");
  EXPECT_LT(j["propellant_kg"].get<double>(), j["eigenaxis_propellant_kg"].get<double>());
  EXPECT_LT(j["final_attitude_error_deg"].get<double>(), 0.5);
  for (const char* key : {"inertia_kg_m2", "thruster_arm_m", "isp_s", "orbit", "sun"}) EXPECT_TRUE(j["model"].contains(key)) << key;
  std::ifstream in(csv);
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header, "t_s,q_w,q_x,q_y,q_z,w_x,w_y,w_z,tau_x,tau_y,tau_z,r_x,r_y,r_z,v_x,v_y,v_z,sun_x,sun_y,sun_z,sunlit");
  const nlohmann::json s = run_json("ssv --trajectory " + csv);
  EXPECT_NEAR(s["min_forward_avg_rate_deg_per_min"].get<double>(), j["planned_ssv"]["min_forward_avg_rate_deg_per_min"].get<double>(), 1e-9);
  std::filesystem::remove(csv);
}

TEST(AnalyzeCli, PlanRejectsBadRequestsInOneLine) {
  expect_rejected("plan --algorithm opm --duration-min 100", "longer than one orbit");
  expect_rejected("plan --algorithm opm --to ypr:0,60,0", "envelope infeasible");
  expect_rejected("plan --algorithm warp", "--algorithm");
  expect_rejected("plan --algorithm opm --to +ZVV", "+ZVV");
}

// `beta-sweep` of the eigenaxis yaw flip: the docs/design.md §12 contract, one row per β from −75° to 75° in 5° steps.
TEST(AnalyzeCli, BetaSweepContract) {
  const nlohmann::json j = run_json("beta-sweep --algorithm eigenaxis --from +XVV --to -XVV --beta-min -75 --beta-max 75 --step 5");
  ASSERT_EQ(j["betas"].size(), 31u);
  EXPECT_DOUBLE_EQ(j["betas"][0]["beta_deg"].get<double>(), -75.0);
  for (const auto& row : j["betas"]) {
    EXPECT_TRUE(row.contains("rate_ssv"));
    EXPECT_TRUE(row.contains("min_sunlit_avg_rate_deg_per_min"));
  }
}

// `montecarlo` (docs/design.md §12): N closed-loop flights of one plan under dispersed truth; statistics consistent with
// the per-run values, the dispersions inside their bounds, progress on stderr, identical output for the same seed.
TEST(AnalyzeCli, MonteCarloContractAndReproducibility) {
  const std::string args = "montecarlo --algorithm opm --from +XVV --to -XVV --beta-deg 0 --nodes 40 --runs 3 --seed 7";
  const CliRun r1 = run(args + " --json");
  ASSERT_EQ(r1.exit_code, 0) << r1.err;
  EXPECT_NE(r1.err.find("montecarlo: 3/3 runs"), std::string::npos) << r1.err;
  const nlohmann::json j = nlohmann::json::parse(r1.out);
  EXPECT_EQ(j["runs"], 3);
  EXPECT_EQ(j["seed"], 7);
  ASSERT_EQ(j["per_run"].size(), 3u);
  const auto& st = j["statistics"]["propellant_kg"];
  EXPECT_EQ(st["count"], 3);
  double lo = 1e9, hi = -1e9, sum = 0.0;
  for (const auto& run_j : j["per_run"]) {
    const double kg = run_j["propellant_kg"].get<double>();
    lo = std::min(lo, kg), hi = std::max(hi, kg), sum += kg;
    EXPECT_GT(kg, 0.0);
    EXPECT_LE(run_j["attitude_error_deg"].get<double>(), 1.0 + 1e-9);
    EXPECT_GE(run_j["density_scale"].get<double>(), 0.5);
    EXPECT_LE(run_j["density_scale"].get<double>(), 2.0);
    // A 1° / 0.01°/s initial error is corrected by the controller long before the end of a 93-min maneuver.
    EXPECT_LT(run_j["final_attitude_error_deg"].get<double>(), 0.5);
  }
  EXPECT_DOUBLE_EQ(st["min"].get<double>(), lo);
  EXPECT_DOUBLE_EQ(st["max"].get<double>(), hi);
  EXPECT_NEAR(st["mean"].get<double>(), sum / 3.0, 1e-12);
  EXPECT_LE(st["p05"].get<double>(), st["p50"].get<double>());
  EXPECT_LE(st["p50"].get<double>(), st["p95"].get<double>());
  for (const char* key : {"min_sunlit_avg_rate_deg_per_min", "max_cone_dwell_min", "final_attitude_error_deg"})
    EXPECT_TRUE(j["statistics"].contains(key)) << key;
  EXPECT_TRUE(j.contains("rate_ssv_runs"));
  EXPECT_TRUE(j.contains("dwell_ssv_runs"));
  EXPECT_TRUE(j.contains("model"));
  // Same seed → the same per-run results (the plan is deterministic, the dispersions depend on seed and index only).
  const nlohmann::json again = run_json(args);
  EXPECT_EQ(again["per_run"], j["per_run"]);
  const nlohmann::json other = run_json("montecarlo --algorithm opm --from +XVV --to -XVV --beta-deg 0 --nodes 40 --runs 1 --seed 8");
  EXPECT_NE(other["per_run"][0]["density_scale"], j["per_run"][0]["density_scale"]);
}

TEST(AnalyzeCli, MonteCarloRejectsBadInputInOneLine) {
  expect_rejected("montecarlo --algorithm opm --runs 0", "--runs");
  expect_rejected("montecarlo --algorithm opm --runs many", "--runs");
  expect_rejected("montecarlo --algorithm opm --seed -3", "--seed");
  expect_rejected("montecarlo --algorithm opm --density-min 2 --density-max 1", "--density-max");
  expect_rejected("montecarlo --algorithm opm --attitude-deg nan", "--attitude-deg");
  expect_rejected("montecarlo --algorithm warp --runs 2", "--algorithm");
}
