#include "ssv_output.hpp"

#include "table.hpp"

namespace gnc::analyze {

nlohmann::json ssv_json(const thermal::SsvReport& r, const thermal::SsvThresholds& th) {
  nlohmann::json windows = nlohmann::json::array();
  for (const auto& w : r.ssv_windows)
    windows.push_back({{"t_start_s", w.t_start_s}, {"avg_rate_deg_per_min", w.min_avg_rate_deg_per_min},
                       {"t_end_s", w.t_end_s}, {"t_worst_s", w.t_worst_s}});
  nlohmann::json axes = nlohmann::json::object();
  for (std::size_t a = 0; a < r.axis_dwell_min.size(); ++a) axes[std::string(thermal::kAxisNames[a])] = r.axis_dwell_min[a];
  const auto& d = r.max_cone_dwell_dir_B;
  return {{"min_forward_avg_rate_deg_per_min",
           r.min_forward_avg_rate_deg_per_min ? nlohmann::json(*r.min_forward_avg_rate_deg_per_min) : nlohmann::json(nullptr)},
          {"min_forward_avg_t_start_s",
           r.min_forward_avg_t_start_s ? nlohmann::json(*r.min_forward_avg_t_start_s) : nlohmann::json(nullptr)},
          {"rate_ssv", r.rate_ssv},
          {"ssv_windows", windows},
          {"max_cone_dwell_min", r.max_cone_dwell_min},
          {"max_cone_dwell_dir_body", {d.x(), d.y(), d.z()}},
          {"axis_dwell_min", axes},
          {"dwell_ssv", r.dwell_ssv},
          {"sunlit_windows", r.sunlit_windows},
          {"thresholds",
           {{"cone_half_angle_deg", th.cone_half_angle_deg}, {"dwell_limit_min", th.dwell_limit_min},
            {"window_min", th.window_min}, {"min_avg_rate_deg_per_min", th.min_avg_rate_deg_per_min}}}};
}

void print_ssv(std::ostream& out, const thermal::SsvReport& r, const thermal::SsvThresholds& th) {
  out << "Rate test (" << fixed(th.window_min, 0) << "-min forward average over fully sunlit windows, threshold "
      << fixed(th.min_avg_rate_deg_per_min, 2) << " deg/min)\n";
  if (r.min_forward_avg_rate_deg_per_min)
    out << "  sunlit windows        " << r.sunlit_windows << "\n  minimum average       "
        << fixed(*r.min_forward_avg_rate_deg_per_min, 3) << " deg/min (window from t = " << fixed(*r.min_forward_avg_t_start_s, 1)
        << " s)\n";
  else
    out << "  no fully sunlit window in the trajectory\n";
  out << "  SSV (rate)            " << (r.rate_ssv ? "YES" : "no") << '\n';
  for (const auto& w : r.ssv_windows)
    out << "    below threshold for windows starting " << fixed(w.t_start_s, 1) << " .. " << fixed(w.t_end_s, 1)
        << " s, lowest " << fixed(w.min_avg_rate_deg_per_min, 3) << " deg/min at " << fixed(w.t_worst_s, 1) << " s\n";
  out << "Dwell test (sun within " << fixed(th.cone_half_angle_deg, 1) << " deg of a body direction, limit "
      << fixed(th.dwell_limit_min, 0) << " min sunlit)\n";
  const auto& d = r.max_cone_dwell_dir_B;
  out << "  maximum dwell         " << fixed(r.max_cone_dwell_min, 2) << " min, body direction [" << fixed(d.x(), 3) << ", "
      << fixed(d.y(), 3) << ", " << fixed(d.z(), 3) << "]\n  half-axes             ";
  for (std::size_t a = 0; a < r.axis_dwell_min.size(); ++a)
    out << thermal::kAxisNames[a] << " " << fixed(r.axis_dwell_min[a], 1) << (a + 1 < r.axis_dwell_min.size() ? ", " : " min\n");
  out << "  SSV (dwell)           " << (r.dwell_ssv ? "YES" : "no") << '\n';
}

}  // namespace gnc::analyze
