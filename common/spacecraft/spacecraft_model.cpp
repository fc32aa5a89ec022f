#include "spacecraft/spacecraft_model.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace gnc::spacecraft {

namespace {

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("spacecraft model: " + what);
}

bool finite(const Vec3& v) { return v.allFinite(); }

}  // namespace

Vec3 SpacecraftModel::propellant_per_torque_impulse_kg_per_nms() const {
  return thruster_arm_m.cwiseInverse() / (isp_s * kStandardGravity_m_per_s2);
}

SpacecraftModel make_spacecraft_model(const config::SpacecraftParams& sc, const config::AeroParams& aero,
                                      const ephem::EarthModel& earth) {
  const Mat3& J = sc.inertia_kg_m2;
  require(J.allFinite(), "inertia must be finite");
  require((J - J.transpose()).isZero(1e-9 * J.norm()), "inertia must be symmetric");
  const Eigen::SelfAdjointEigenSolver<Mat3> eig(J);
  require(eig.eigenvalues().minCoeff() > 0.0, "inertia must be positive definite");
  require(finite(sc.thruster_arm_m) && sc.thruster_arm_m.minCoeff() > 0.0, "thruster arms must be positive");
  require(std::isfinite(sc.jet_thrust_n) && sc.jet_thrust_n > 0.0, "jet thrust must be positive");
  require(std::isfinite(sc.isp_s) && sc.isp_s > 0.0, "Isp must be positive");
  require(std::isfinite(sc.min_on_time_s) && sc.min_on_time_s >= 0.0, "minimum on-time must be >= 0");
  require(std::isfinite(earth.mu_m3_per_s2) && earth.mu_m3_per_s2 > 0.0, "mu must be positive");
  require(std::isfinite(earth.radius_m) && earth.radius_m > 0.0, "Earth radius must be positive");
  require(std::isfinite(aero.rho0_kg_per_m3) && aero.rho0_kg_per_m3 >= 0.0, "rho0 must be >= 0");
  require(std::isfinite(aero.rho0_altitude_m), "rho0 altitude must be finite");
  require(std::isfinite(aero.scale_height_m) && aero.scale_height_m > 0.0, "scale height must be positive");
  require(std::isfinite(aero.drag_coefficient) && aero.drag_coefficient >= 0.0, "drag coefficient must be >= 0");
  require(std::isfinite(aero.area_m2) && aero.area_m2 >= 0.0, "area must be >= 0");
  require(finite(aero.r_cp_m), "centre of pressure must be finite");

  SpacecraftModel m;
  m.inertia_kg_m2 = 0.5 * (J + J.transpose());
  m.inverse_inertia = m.inertia_kg_m2.inverse();
  m.thruster_arm_m = sc.thruster_arm_m;
  m.jet_thrust_n = sc.jet_thrust_n;
  m.isp_s = sc.isp_s;
  m.min_on_time_s = sc.min_on_time_s;
  m.environment.mu_m3_per_s2 = earth.mu_m3_per_s2;
  m.environment.earth_radius_m = earth.radius_m;
  m.environment.aero = aero;
  return m;
}

SpacecraftModel make_spacecraft_model(const config::IssConfig& config) {
  return make_spacecraft_model(config.spacecraft, config.aero, config.orbit.earth);
}

}  // namespace gnc::spacecraft
