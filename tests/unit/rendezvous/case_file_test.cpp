// Case files: the seed cases load; malformed files get one clear line naming the file and the field.
#include <gtest/gtest.h>

#include <filesystem>
#include <cmath>
#include <fstream>

#include "seed_cases.hpp"

namespace gnc::rendezvous {
namespace {

std::string write_temp(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / ("gnc_rdv_" + name + ".json");
  std::ofstream(path) << text;
  return path.string();
}

// The message of the CaseFileError a file raises ("" if none).
std::string error_of(const std::string& path) {
  try {
    load_case_file(path);
  } catch (const CaseFileError& e) {
    return e.what();
  }
  return "";
}

const char* kMinimal = R"({"orbit": {"alt_km": 460, "incl_deg": 51.6}, "B": [1, 2, 3, 4],
  "points": [{"psi_rad": 10}, {"psi_rad": 7}, {"psi_rad": 3}, {"psi_rad": 0.5}]})";

TEST(rendezvous_CaseFile, SeedCasesLoad) {
  for (const auto& file : test::seed_case_files()) {
    const auto c = test::load_seed_case(file);
    EXPECT_EQ(c.points.size(), 4u) << file;
    EXPECT_TRUE(c.reference && c.search && c.split && c.optimum) << file;
    EXPECT_EQ(c.kappa_mode, KappaMode::fitted);
    ASSERT_TRUE(c.optimum->min_altitude_m.has_value()) << file;  // the default floor
    EXPECT_EQ(*c.optimum->min_altitude_m, kDefaultMinAltitudeM);
  }
  const auto no_floor = parse_case(
      nlohmann::json::parse(R"({"orbit": {"alt_km": 460}, "B": [1, 2, 3, 4], "optimum": {"grid_step_deg": 1, "span_h": 1, "min_altitude_km": null}})"),
      "inline");
  EXPECT_FALSE(no_floor.optimum->min_altitude_m.has_value());
  const auto c3 = test::load_seed_case("atv_case3_noncoplanar.json");
  EXPECT_EQ(c3.mode, CaseMode::noncoplanar);
  EXPECT_TRUE(c3.points[0].components.lateral);
  EXPECT_FALSE(c3.points[2].components.lateral);
  EXPECT_EQ(c3.split->form, WeightForm::lateral_in_first);
  const auto c1 = test::load_seed_case("atv_case1_coplanar.json");
  EXPECT_NEAR(c1.points[0].psi_rad, 295.87, 0.005);  // Table 1 (φ₁ corrected), from rev 1, u = 130°
  // 72 h at 1°: the points of ψ ∈ [0, n·72 h] on whole degrees of u, ψ = 0, and the 4 points of the case.
  const double span = std::sqrt(3.986004418e14 / std::pow(6378.137e3 + 350e3, 3)) * 72.0 * 3600.0;
  const auto grid = optimum_grid(c1);
  EXPECT_NEAR(double(grid.size()), span / (M_PI / 180.0) + 5.0, 1.0);
  for (std::size_t i = 0; i + 4 < grid.size(); ++i) {
    EXPECT_GE(grid[i].psi_rad, 0.0);
    EXPECT_LE(grid[i].psi_rad, span);
    const double u_deg = u_of(*c1.rendezvous, grid[i].psi_rad) * 180.0 / M_PI;
    if (grid[i].psi_rad > 0.0) {
      EXPECT_NEAR(u_deg, std::round(u_deg), 1e-6) << i;
    }
  }
}

// The budget count agrees with the grids the planner would build: exactly for windows of whole revolutions (every
// point before rendezvous), an upper bound once points after rendezvous are cut.
TEST(rendezvous_CaseFile, GridPointCountMatchesTheGridsItStandsFor) {
  for (const auto& file : test::seed_case_files()) {
    const auto c = test::load_seed_case(file);
    double built = double(optimum_grid(c).size());
    for (const auto& w : search_windows(c)) built += double(w.psi_candidates_rad.size());
    const double counted = grid_point_count(c);
    EXPECT_GE(counted, built) << file;
    EXPECT_LE(counted, built + 2.0 + 0.02 * built) << file << ": the count may only add the points cut at rendezvous";
  }
  const auto big = parse_case(nlohmann::json::parse(R"({"orbit": {"alt_km": 460}, "B": [1, 2, 3, 4],
    "rendezvous": {"rev": 100, "u_deg": 0},
    "search": {"grid_step_deg": 0.5, "windows": [{"rev_first": 1, "rev_last": 46, "u_from_deg": 0, "u_to_deg": 360, "components": "T"},
                                                {"rev_first": 1, "rev_last": 46, "u_from_deg": 0, "u_to_deg": 360, "components": "T"}]}})"),
                              "big");
  EXPECT_DOUBLE_EQ(grid_point_count(big), 2.0 * 46.0 * 721.0);  // 721 points per revolution at 0.5 deg
}

TEST(rendezvous_CaseFile, MinimalCaseLoads) {
  const auto c = load_case_file(write_temp("minimal", kMinimal));
  EXPECT_EQ(c.b.size(), 4);
  EXPECT_EQ(c.kappa_mode, KappaMode::zero);
  EXPECT_FALSE(c.rendezvous);
}

struct Malformed {
  std::string name;
  std::string text;
  std::string expect;  // substring of the message
};

std::string MalformedName(const ::testing::TestParamInfo<Malformed>& p) { return p.param.name; }

class CaseFileErrors : public ::testing::TestWithParam<Malformed> {};

TEST_P(CaseFileErrors, OneClearLineNamingFileAndField) {
  const auto& m = GetParam();
  const std::string path = write_temp(m.name, m.text);
  const std::string msg = error_of(path);
  ASSERT_FALSE(msg.empty()) << m.name;
  EXPECT_EQ(msg.rfind(path, 0), 0u) << msg;  // starts with the file name
  EXPECT_NE(msg.find(m.expect), std::string::npos) << msg;
  EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
}

INSTANTIATE_TEST_SUITE_P(rendezvous_Cases, CaseFileErrors,
    ::testing::Values(
        Malformed{"not_json", "{ orbit: ", "not valid JSON"},
        Malformed{"not_object", "[1, 2]", "must be a JSON object"},
        Malformed{"b_length", R"({"orbit": {"alt_km": 460}, "B": [1, 2, 3]})", "B: must have 4"},
        Malformed{"b_string", R"({"orbit": {"alt_km": 460}, "B": [1, "x", 3, 4]})", "B: component 2"},
        Malformed{"b_missing", R"({"orbit": {"alt_km": 460}})", "B: missing"},
        Malformed{"orbit_missing", R"({"B": [1, 2, 3, 4]})", "orbit: missing"},
        Malformed{"orbit_both", R"({"orbit": {"alt_km": 460, "n_rad_s": 0.001}, "B": [1, 2, 3, 4]})",
                  "exactly one of alt_km"},
        Malformed{"alt_negative", R"({"orbit": {"alt_km": -5}, "B": [1, 2, 3, 4]})", "orbit.alt_km"},
        Malformed{"mode", R"({"orbit": {"alt_km": 460}, "B": [1, 2, 3, 4], "mode": "sideways"})",
                  "mode: unknown mode"},
        Malformed{"mode_rows", R"({"orbit": {"alt_km": 460}, "B": [1, 2, 3, 4], "mode": "noncoplanar"})",
                  "needs 6 components"},
        Malformed{"psi_negative", R"({"orbit": {"alt_km": 460}, "B": [1, 2, 3, 4], "points": [{"psi_rad": -1}]})",
                  "points[0].psi_rad"},
        Malformed{"point_rev_no_rdv", R"({"orbit": {"alt_km": 460}, "B": [1, 2, 3, 4], "points": [{"rev": 1, "u_deg": 3}]})",
                  "rendezvous"},
        Malformed{"point_mismatch",
                  R"({"orbit": {"alt_km": 460}, "rendezvous": {"rev": 2, "u_deg": 0}, "B": [1, 2, 3, 4],
                      "points": [{"rev": 1, "u_deg": 0, "psi_rad": 7.0}]})",
                  "disagrees"},
        Malformed{"w_coplanar", R"({"orbit": {"alt_km": 460}, "B": [1, 2, 3, 4], "points": [{"psi_rad": 1, "components": "TW"}]})",
                  "points[0].components"},
        Malformed{"unknown_field", R"({"orbit": {"alt_km": 460}, "B": [1, 2, 3, 4], "windwos": []})",
                  "windwos: unknown field"},
        Malformed{"kappa_fitted", R"({"orbit": {"alt_km": 460}, "B": [1, 2, 3, 4], "kappa": "fitted"})",
                  "kappa: \"fitted\" needs"},
        Malformed{"kappa_word", R"({"orbit": {"alt_km": 460}, "B": [1, 2, 3, 4], "kappa": "big"})", "kappa:"},
        Malformed{"empty_windows",
                  R"({"orbit": {"alt_km": 460}, "rendezvous": {"rev": 3, "u_deg": 0}, "B": [1, 2, 3, 4],
                      "search": {"grid_step_deg": 1, "windows": []}})",
                  "search.windows: must not be empty"},
        Malformed{"window_order",
                  R"({"orbit": {"alt_km": 460}, "rendezvous": {"rev": 3, "u_deg": 0}, "B": [1, 2, 3, 4],
                      "search": {"grid_step_deg": 1, "windows": [{"rev": 1, "u_from_deg": 50, "u_to_deg": 10}]}})",
                  "search.windows[0]"},
        Malformed{"split_form", R"({"orbit": {"alt_km": 460}, "B": [1, 2, 3, 4], "split": {"alpha": 0.5, "form": "16"}})",
                  "split.form"},
        Malformed{"split_alpha", R"({"orbit": {"alt_km": 460}, "B": [1, 2, 3, 4], "split": {"alpha": 2}})",
                  "split.alpha"},
        Malformed{"optimum_span", R"({"orbit": {"alt_km": 460}, "B": [1, 2, 3, 4], "optimum": {"grid_step_deg": 1}})",
                  "optimum: give exactly one of"},
        Malformed{"optimum_cap",
                  R"({"orbit": {"alt_km": 460}, "B": [1, 2, 3, 4], "optimum": {"grid_step_deg": 1, "span_h": 1, "cap_per_burn_mps": 0}})",
                  "optimum.cap_per_burn_mps"},
        Malformed{"optimum_floor_negative",
                  R"({"orbit": {"alt_km": 460}, "B": [1, 2, 3, 4], "optimum": {"grid_step_deg": 1, "span_h": 1, "min_altitude_km": -5}})",
                  "optimum.min_altitude_km: must be at least 0 km"},
        Malformed{"optimum_floor_above_orbit",
                  R"({"orbit": {"alt_km": 460}, "B": [1, 2, 3, 4], "optimum": {"grid_step_deg": 1, "span_h": 1, "min_altitude_km": 470}})",
                  "optimum.min_altitude_km: must be below the station's orbit altitude"},
        Malformed{"optimum_floor_text",
                  R"({"orbit": {"alt_km": 460}, "B": [1, 2, 3, 4], "optimum": {"grid_step_deg": 1, "span_h": 1, "min_altitude_km": "low"}})",
                  "optimum.min_altitude_km"},
        Malformed{"vehicle_zero_thrust", R"({"orbit": {"alt_km": 460}, "B": [1, 2, 3, 4], "vehicle": {"thrust_n": 0}})",
                  "vehicle: thrust_n must be finite and > 0"},
        Malformed{"vehicle_negative_mass", R"({"orbit": {"alt_km": 460}, "B": [1, 2, 3, 4], "vehicle": {"mass_kg": -1}})",
                  "vehicle: mass_kg must be finite and > 0"},
        Malformed{"vehicle_isp", R"({"orbit": {"alt_km": 460}, "B": [1, 2, 3, 4], "vehicle": {"isp_s": 4000}})",
                  "vehicle: isp_s must be within [50, 500] s"},
        Malformed{"vehicle_unknown", R"({"orbit": {"alt_km": 460}, "B": [1, 2, 3, 4], "vehicle": {"thrust": 400}})",
                  "vehicle.thrust: unknown field"}),
    MalformedName);

TEST(rendezvous_CaseFile, MissingFile) {
  const std::string msg = error_of("/nonexistent/dir/case.json");
  EXPECT_NE(msg.find("/nonexistent/dir/case.json: cannot open"), std::string::npos) << msg;
}

}  // namespace
}  // namespace gnc::rendezvous
