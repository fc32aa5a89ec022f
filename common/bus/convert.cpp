#include "bus/convert.hpp"

#include <cmath>
#include <stdexcept>

namespace gnc::bus {

gnc::Header make_header(std::string_view source, std::uint64_t seq, double t_s, std::uint64_t tick) {
  gnc::Header h;
  h.source(bounded(source, 32, "header.source"));
  h.seq(seq);
  gnc::SimTime stamp;
  stamp.t_s(t_s);
  stamp.tick(tick);
  h.stamp(stamp);
  return h;
}

std::string bounded(std::string_view value, std::size_t bound, std::string_view field) {
  if (value.size() > bound)
    throw std::length_error(std::string(field) + " is " + std::to_string(value.size()) + " characters, the limit is " +
                            std::to_string(bound));
  return std::string(value);
}

gnc::EphemerisState to_wire(const ephem::EphemerisSnapshot& s, const ephem::OrbitEvents& ev) {
  gnc::EphemerisState out;
  out.r_I(to_wire(s.orbit.r_I));
  out.v_I(to_wire(s.orbit.v_I));
  out.q_L_I(to_wire(s.q_L_I));
  out.w_LI_I(to_wire(s.w_LI_I));
  out.sun_I(to_wire(s.sun_I));
  out.beta_deg(math::rad_to_deg(s.beta_rad));
  out.sunlit(s.sunlit);
  out.orbit_angle_from_noon_deg(math::rad_to_deg(s.orbit_angle_from_noon_rad));
  out.orbit_noon_t_s(ev.noon_t_s);
  out.next_orbit_noon_t_s(ev.next_noon_t_s);
  out.has_eclipse(ev.eclipse_entry_t_s.has_value() && ev.eclipse_exit_t_s.has_value());
  out.eclipse_entry_t_s(ev.eclipse_entry_t_s.value_or(0.0));
  out.eclipse_exit_t_s(ev.eclipse_exit_t_s.value_or(0.0));
  return out;
}

ephem::EphemerisSnapshot from_wire(const gnc::EphemerisState& e) {
  ephem::EphemerisSnapshot s;
  s.t_s = e.header().stamp().t_s();
  s.orbit.r_I = from_wire(e.r_I());
  s.orbit.v_I = from_wire(e.v_I());
  s.q_L_I = from_wire(e.q_L_I()).normalized();
  s.w_LI_I = from_wire(e.w_LI_I());
  s.sun_I = from_wire(e.sun_I());
  s.beta_rad = math::deg_to_rad(e.beta_deg());
  s.sunlit = e.sunlit();
  s.orbit_angle_from_noon_rad = math::deg_to_rad(e.orbit_angle_from_noon_deg());
  return s;
}

ScenarioGeometry scenario_of(const gnc::EphemerisState& e) {
  return {e.synthetic_geometry(), e.synthetic_beta_deg(), e.epoch_jd_utc()};
}

ephem::EphemerisModel make_ephemeris_model(const ephem::CircularOrbitParams& orbit, const ScenarioGeometry& scenario) {
  if (scenario.synthetic) return ephem::EphemerisModel::synthetic_beta(math::deg_to_rad(scenario.beta_deg), orbit);
  return {ephem::CircularOrbit(orbit), ephem::SunModel::from_epoch(scenario.epoch_jd_utc)};
}

}  // namespace gnc::bus
