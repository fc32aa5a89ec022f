#include "config/iss_config.hpp"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <set>

#include "ephemeris/almanac.hpp"
#include "paths/data_dir.hpp"

namespace gnc::config {
namespace {

using nlohmann::json;

class Reader {
 public:
  Reader(const json& node, std::string path, const std::string& source) : node_(node), path_(std::move(path)), source_(source) {
    if (!node_.is_object()) fail("must be an object");
  }
  [[noreturn]] void fail(const std::string& what, const std::string& key = "") const {
    const std::string where = key.empty() ? path_ : (path_.empty() ? key : path_ + "." + key);
    throw ConfigError(source_ + ": " + (where.empty() ? "" : where + ": ") + what);
  }
  const json& at(const std::string& key) {
    seen_.insert(key);
    if (!node_.contains(key)) fail("missing", key);
    return node_.at(key);
  }
  double number(const std::string& key, double lo, double hi, bool lo_inclusive = false) {
    const json& v = at(key);
    if (!v.is_number()) fail("must be a number", key);
    const double x = v.get<double>();
    if (!std::isfinite(x) || x > hi || x < lo || (!lo_inclusive && x == lo))
      fail("must be within " + std::string(lo_inclusive ? "[" : "(") + std::to_string(lo) + ", " + std::to_string(hi) + "]", key);
    return x;
  }
  bool boolean(const std::string& key) {
    const json& v = at(key);
    if (!v.is_boolean()) fail("must be true or false", key);
    return v.get<bool>();
  }
  std::string text(const std::string& key) {
    const json& v = at(key);
    if (!v.is_string()) fail("must be a string", key);
    return v.get<std::string>();
  }
  math::Vec3 vec3(const std::string& key, double lo, double hi) {
    const json& v = at(key);
    if (!v.is_array() || v.size() != 3) fail("must be an array of 3 numbers", key);
    math::Vec3 out;
    for (int i = 0; i < 3; ++i) {
      if (!v[i].is_number() || !std::isfinite(v[i].get<double>()) || v[i].get<double>() < lo || v[i].get<double>() > hi)
        fail("element " + std::to_string(i) + " must be a number within [" + std::to_string(lo) + ", " + std::to_string(hi) + "]", key);
      out[i] = v[i].get<double>();
    }
    return out;
  }
  Reader child(const std::string& key) { return Reader(at(key), path_.empty() ? key : path_ + "." + key, source_); }
  // Unknown keys are typos until proven otherwise.
  void done() const {
    for (const auto& [key, value] : node_.items())
      if (!seen_.count(key)) fail("unknown key", key);
  }
  const std::string& path() const { return path_; }

 private:
  const json& node_;
  std::string path_;
  const std::string& source_;
  std::set<std::string> seen_;
};

}  // namespace

std::string default_config_path() {
  return paths::data_file("GNC_CONFIG", "config/iss.json");
}

IssConfig parse_config(const json& doc, const std::string& source) {
  IssConfig c;
  c.source = source;
  Reader root(doc, "", source);
  c.about = root.text("about");

  Reader earth = root.child("earth");
  c.orbit.earth.mu_m3_per_s2 = earth.number("mu_m3_per_s2", 0.0, 1e16);
  c.orbit.earth.radius_m = earth.number("radius_km", 0.0, 1e5) * 1e3;
  c.orbit.earth.j2 = earth.number("j2", -1.0, 1.0, true);
  earth.done();

  Reader orbit = root.child("orbit");
  c.orbit.altitude_m = orbit.number("altitude_km", 100.0, 50000.0, true) * 1e3;
  c.orbit.inclination_rad = math::deg_to_rad(orbit.number("inclination_deg", 0.0, 180.0, true));
  c.orbit.raan_epoch_rad = math::deg_to_rad(orbit.number("raan_deg", -360.0, 360.0, true));
  c.orbit.arg_lat_epoch_rad = math::deg_to_rad(orbit.number("arg_lat_deg", -360.0, 360.0, true));
  c.orbit.j2_nodal_regression = orbit.boolean("j2_nodal_regression");
  c.epoch_utc = orbit.text("epoch_utc");
  try {
    c.epoch_jd_utc = ephem::julian_date_from_iso8601(c.epoch_utc);
  } catch (const std::invalid_argument& e) {
    orbit.fail(e.what(), "epoch_utc");
  }
  orbit.done();

  Reader sc = root.child("spacecraft");
  {
    const json& J = sc.at("inertia_kg_m2");
    if (!J.is_array() || J.size() != 3) sc.fail("must be a 3×3 array", "inertia_kg_m2");
    for (int i = 0; i < 3; ++i) {
      if (!J[i].is_array() || J[i].size() != 3) sc.fail("must be a 3×3 array", "inertia_kg_m2");
      for (int j = 0; j < 3; ++j) {
        if (!J[i][j].is_number() || !std::isfinite(J[i][j].get<double>())) sc.fail("must hold finite numbers", "inertia_kg_m2");
        c.spacecraft.inertia_kg_m2(i, j) = J[i][j].get<double>();
      }
    }
    const math::Mat3& I = c.spacecraft.inertia_kg_m2;
    if (!(I - I.transpose()).isZero(1e-9 * I.norm())) sc.fail("must be symmetric", "inertia_kg_m2");
    const Eigen::SelfAdjointEigenSolver<math::Mat3> eig(I);
    const auto p = eig.eigenvalues();
    if (!(p.minCoeff() > 0.0)) sc.fail("must be positive definite", "inertia_kg_m2");
    if (p(0) + p(1) < p(2) * (1.0 - 1e-12)) sc.fail("principal moments violate the triangle inequality", "inertia_kg_m2");
  }
  c.spacecraft.thruster_arm_m = sc.vec3("thruster_arm_m", 1e-3, 1e3);
  c.spacecraft.jet_thrust_n = sc.number("jet_thrust_n", 0.0, 1e5);
  c.spacecraft.isp_s = sc.number("isp_s", 0.0, 1e4);
  c.spacecraft.min_on_time_s = sc.number("min_on_time_s", 0.0, 10.0, true);
  sc.done();

  Reader aero = root.child("aero");
  c.aero.rho0_kg_per_m3 = aero.number("rho0_kg_per_m3", 0.0, 1.0, true);
  c.aero.rho0_altitude_m = aero.number("rho0_altitude_km", 0.0, 50000.0, true) * 1e3;
  c.aero.scale_height_m = aero.number("scale_height_km", 0.0, 1e4) * 1e3;
  c.aero.drag_coefficient = aero.number("drag_coefficient", 0.0, 10.0, true);
  c.aero.area_m2 = aero.number("area_m2", 0.0, 1e6, true);
  c.aero.r_cp_m = aero.vec3("r_cp_m", -1e3, 1e3);
  aero.done();

  Reader th = root.child("thermal");
  c.thermal.cone_half_angle_deg = th.number("cone_half_angle_deg", 0.0, 90.0);
  c.thermal.dwell_limit_min = th.number("dwell_limit_min", 0.0, 1e4);
  c.thermal.window_min = th.number("window_min", 0.0, 1e3);
  c.thermal.min_avg_rate_deg_per_min = th.number("min_avg_rate_deg_per_min", 0.0, 1e3);
  th.done();

  Reader control = root.child("control");
  c.control_rate_hz = control.number("rate_hz", 1.0, 100.0, true);
  control.done();
  root.done();
  return c;
}

IssConfig load_config(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ConfigError(path + ": cannot open for reading");
  json doc;
  try {
    doc = json::parse(in);
  } catch (const json::parse_error& e) {
    throw ConfigError(path + ": not valid JSON: " + e.what());
  }
  return parse_config(doc, path);
}

json to_json(const IssConfig& c) {
  json J = json::array();
  for (int i = 0; i < 3; ++i) J.push_back({c.spacecraft.inertia_kg_m2(i, 0), c.spacecraft.inertia_kg_m2(i, 1), c.spacecraft.inertia_kg_m2(i, 2)});
  const auto v3 = [](const math::Vec3& v) { return json::array({v.x(), v.y(), v.z()}); };
  return {
      {"source", c.source},
      {"about", c.about},
      {"earth", {{"mu_m3_per_s2", c.orbit.earth.mu_m3_per_s2}, {"radius_km", c.orbit.earth.radius_m / 1e3}, {"j2", c.orbit.earth.j2}}},
      {"orbit",
       {{"altitude_km", c.orbit.altitude_m / 1e3},
        {"inclination_deg", math::rad_to_deg(c.orbit.inclination_rad)},
        {"raan_deg", math::rad_to_deg(c.orbit.raan_epoch_rad)},
        {"arg_lat_deg", math::rad_to_deg(c.orbit.arg_lat_epoch_rad)},
        {"j2_nodal_regression", c.orbit.j2_nodal_regression},
        {"epoch_utc", c.epoch_utc}}},
      {"spacecraft",
       {{"inertia_kg_m2", J},
        {"thruster_arm_m", v3(c.spacecraft.thruster_arm_m)},
        {"jet_thrust_n", c.spacecraft.jet_thrust_n},
        {"isp_s", c.spacecraft.isp_s},
        {"min_on_time_s", c.spacecraft.min_on_time_s}}},
      {"aero",
       {{"rho0_kg_per_m3", c.aero.rho0_kg_per_m3},
        {"rho0_altitude_km", c.aero.rho0_altitude_m / 1e3},
        {"scale_height_km", c.aero.scale_height_m / 1e3},
        {"drag_coefficient", c.aero.drag_coefficient},
        {"area_m2", c.aero.area_m2},
        {"r_cp_m", v3(c.aero.r_cp_m)}}},
      {"thermal",
       {{"cone_half_angle_deg", c.thermal.cone_half_angle_deg},
        {"dwell_limit_min", c.thermal.dwell_limit_min},
        {"window_min", c.thermal.window_min},
        {"min_avg_rate_deg_per_min", c.thermal.min_avg_rate_deg_per_min}}},
      {"control", {{"rate_hz", c.control_rate_hz}}},
  };
}

}  // namespace gnc::config
