#pragma once
// The OPM/TCOPM as an Ipopt TNLP over the Hermite–Simpson transcription (transcription.hpp).
//   minimise   Σ_seg (T h / 6) Σ_i c_i (ū_k,i + 4 ū_m,i + ū_{k+1},i),  ū = u⁺ + u⁻   (L1 propellant, kg; linear)
//   subject to the defects; at every point but the first: nadir_B,z ≥ cos(tilt_max), |ŵ − ŵ_LVLH|² ≤ ŵ_max²;
//              TCOPM at every point: ρ̂² − |ŵ × s_B|² ≤ 0, and per sunlit window S(t_b) − S(t_a) ≥ threshold;
//              q_0, ŵ_0, S_0 = 0 fixed (bounds); ŵ_N fixed; vec(q_f⁻¹ ⊗ q_N) = 0 (3 linear rows);
//              per segment and each of the 6 u± (when PlanRequest::nonnegative_control_interpolant):
//              4 u_mid − u_k − u_{k+1} ≥ 0 (the quadratic interpolant stays ≥ 0, so Simpson's rule on it is exact).
// Jacobian: per point, first-order forward AD of point_function over (q, ŵ); the control and S parts are
// constant. Hessian of the Lagrangian: per point one nested forward-AD pass on μ_jᵀ point_function with μ_j
// the multipliers of every row the point enters, mapped through the defect coefficients; plus 2λ on ρ̂².
#include <IpTNLP.hpp>

#include <atomic>
#include <map>
#include <vector>

#include "planning/optimal/sunlit_windows.hpp"
#include "planning/optimal/transcription.hpp"

namespace gnc::planning::optimal {

// A primal–dual point of one NLP (for warm starts), with the problem's dimensions to check compatibility.
struct PrimalDual {
  std::vector<double> x, z_L, z_U, lambda;
  bool has_duals() const { return !lambda.empty(); }
};

struct NlpOutcome {
  Ipopt::SolverReturn status = Ipopt::INTERNAL_ERROR;
  double objective_kg = 0.0;
  int iterations = 0;
  PrimalDual solution;
};

class AttitudeNlp : public Ipopt::TNLP {
 public:
  // `windows` only for TCOPM; `threshold_rad` is the right-hand side of every window row.
  AttitudeNlp(const Transcription& tr, std::vector<SunlitWindow> windows, double threshold_rad,
              PrimalDual start, const std::atomic<bool>* cancel, const std::atomic<bool>* stop = nullptr);

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g, Ipopt::Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override;
  bool get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index m, Ipopt::Number* g_l,
                       Ipopt::Number* g_u) override;
  bool get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x, bool init_z, Ipopt::Number* z_L,
                          Ipopt::Number* z_U, Ipopt::Index m, bool init_lambda, Ipopt::Number* lambda) override;
  bool eval_f(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Number& obj_value) override;
  bool eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Number* grad_f) override;
  bool eval_g(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Index m, Ipopt::Number* g) override;
  bool eval_jac_g(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Index m, Ipopt::Index nele_jac,
                  Ipopt::Index* iRow, Ipopt::Index* jCol, Ipopt::Number* values) override;
  bool eval_h(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Number obj_factor, Ipopt::Index m,
              const Ipopt::Number* lambda, bool new_lambda, Ipopt::Index nele_hess, Ipopt::Index* iRow,
              Ipopt::Index* jCol, Ipopt::Number* values) override;
  void finalize_solution(Ipopt::SolverReturn status, Ipopt::Index n, const Ipopt::Number* x, const Ipopt::Number* z_L,
                         const Ipopt::Number* z_U, Ipopt::Index m, const Ipopt::Number* g,
                         const Ipopt::Number* lambda, Ipopt::Number obj_value, const Ipopt::IpoptData* ip_data,
                         Ipopt::IpoptCalculatedQuantities* ip_cq) override;
  bool intermediate_callback(Ipopt::AlgorithmMode mode, Ipopt::Index iter, Ipopt::Number obj_value,
                             Ipopt::Number inf_pr, Ipopt::Number inf_du, Ipopt::Number mu, Ipopt::Number d_norm,
                             Ipopt::Number regularization_size, Ipopt::Number alpha_du, Ipopt::Number alpha_pr,
                             Ipopt::Index ls_trials, const Ipopt::IpoptData* ip_data,
                             Ipopt::IpoptCalculatedQuantities* ip_cq) override;

  int n_vars() const { return tr_.n_vars(); }
  int n_constraints() const { return m_; }
  const NlpOutcome& outcome() const { return outcome_; }

  // Objective (kg) of a primal point; the L1 propellant of the transcription's controls.
  double objective_kg(const double* x) const;
  // A primal–dual point of `from` (an NLP on the same grid, e.g. the OPM a TCOPM continues from) carried onto this
  // NLP: rows and variables both have keep their multipliers, the rest get 0; the primal point is `x`.
  PrimalDual lift_point(const AttitudeNlp& from, const PrimalDual& point, std::vector<double> x) const;

  // S(t) − S(t0) of the transcription's interpolant, as linear coefficients on the variables.
  std::map<int, double> sun_integral_coefficients(double t_s) const;

 private:
  template <class Put> void jacobian(const double* x, Put&& put) const;
  int seg_row(int k, int type, int i) const { return (k * 2 + type) * tr_.states() + i; }

  const Transcription& tr_;
  std::vector<SunlitWindow> windows_;
  double threshold_rad_ = 0.0;
  PrimalDual start_;
  const std::atomic<bool>* cancel_ = nullptr;
  const std::atomic<bool>* stop_ = nullptr;  // a second flag (e.g. the planner's "another chain already won")
  bool tilt_on_ = false;
  double cos_tilt_ = -1.0, rel_rate_max_sq_ = 0.0;
  std::vector<int> tilt_row_, rel_row_, sun_row_;
  int final_row_ = 0, window_row_ = 0, control_row_ = 0, control_rows_ = 0, m_ = 0;
  Eigen::Matrix<double, 3, 4> final_map_;
  std::vector<std::map<int, double>> window_coeffs_;
  std::vector<Ipopt::Index> jac_rows_, jac_cols_;
  std::vector<Ipopt::Index> hess_rows_, hess_cols_;
  NlpOutcome outcome_;
  int last_iter_ = 0;
};

}  // namespace gnc::planning::optimal
