#pragma once
// The discretised problem of the constrained optimum (optimum.hpp), shared by its phases: the grid's influence
// columns (row-scaled), the caps, the altitude-floor rows generated so far, and the columns (point, direction) of
// the restricted problems. Internal to gnc_rendezvous.
#include <Eigen/Dense>

#include <utility>
#include <vector>

#include "rendezvous/optimum.hpp"

namespace gnc::rendezvous::detail {

// "No bound" for a cap: Ipopt treats bounds beyond 1e19 as infinite.
inline constexpr double kIpoptInfinity = 2e19;

// The discretised problem: every grid point j may carry an impulse in the component space (k components);
// rows are scaled to unit largest coefficient so that the restricted LPs are well conditioned.
struct Problem {
  int rows = 0;                       // equations used (4 or 6)
  int points = 0;                     // J
  int comps = 0;                      // k components per point
  std::vector<Axis> axes;             // the k components
  Eigen::MatrixXd columns;            // rows × (J k), unscaled: column of component c at point j is j k + c
  Eigen::VectorXd row_scale;          // rows
  Eigen::MatrixXd scaled;             // columns with row r divided by row_scale[r]
  Eigen::VectorXd b;                  // unscaled
  Eigen::VectorXd b_scaled;
  std::vector<int> revolution_index;  // per point: index of its revolution-cap constraint, or −1
  int revolution_caps = 0;            // R
  double burn_cap = kIpoptInfinity;
  double revolution_cap = kIpoptInfinity;
  // Altitude-floor rows (optimum.hpp): row r reads Σ_j g_rjᵀ Δv_j ≤ alt_h[r] (m/s), g_rj = −A₁(ψ_j − ψ_r) over
  // the k components, zero for ψ_j < ψ_r (impulses after the sampled time).
  std::vector<double> psi;               // per point
  double kappa = 0.0;
  std::vector<double> alt_psi;           // the sample's ψ, or the first ψ of an averaged window
  std::vector<double> alt_psi_end;       // = alt_psi for a sample row; the window's last ψ for an averaged row
  std::vector<Eigen::VectorXd> alt_g;    // J k each, unscaled
  std::vector<double> alt_h;             // unscaled
  std::vector<double> alt_scale;         // max |coefficient| of the row
  double alt_bound = 0.0;                // n (h_ref − h_min) of the floor, m/s (0: no floor)
  double alt_mean_motion_rad_per_s = 0.0;
  int alt_rows() const { return int(alt_psi.size()); }
  // Coefficients of row r on the components at point j, scaled by the row's scale.
  Eigen::VectorXd alt_coef(int r, int j) const {
    return alt_g[std::size_t(r)].segment(Eigen::Index(j) * comps, comps) / alt_scale[std::size_t(r)];
  }
  void add_row(double psi_first, double psi_last, Eigen::VectorXd g, double rhs);
  // Row of one sample: Σ_{ψ_j ≥ ψ_s} −A₁(ψ_j − ψ_s) Δv_j ≤ rhs.
  void add_altitude_row(double psi_s, double rhs);
  // Mean of the sample rows of samples [first, last] (ψ decreasing with the index): a valid inequality (an
  // average of valid ones) that holds the revolution's mean altitude above the floor — the secular part of the
  // constraint (the along-track drift of a revolution is −3π times its mean radial offset), which the rows of
  // single samples only reach after many rounds. Coefficients in closed form with sums of cos φ_s and sin φ_s
  // (φ = ψ (1 − κ)): Σ_s 2(1 − cos(φ_j − φ_s)) = 2 N − 2 (cos φ_j Σ cos φ_s + sin φ_j Σ sin φ_s),
  // Σ_s sin(φ_j − φ_s) = sin φ_j Σ cos φ_s − cos φ_j Σ sin φ_s, over the window's samples with ψ_s ≤ ψ_j.
  void add_window_row(const std::vector<double>& sample_psi, std::size_t first, std::size_t last, double rhs);
};

// A column of the restricted LP: a unit direction u at grid point j (coefficients A_j u); its variable is
// the magnitude of the impulse along u.
struct Column {
  int point = 0;
  Eigen::VectorXd u;  // k
  Eigen::VectorXd a;  // scaled rows
};

// Validates the inputs (optimum.hpp's contract) and builds the problem on the grid's distinct times (`grid` out).
Problem make_problem(const LinearModel& model, const std::vector<GridPoint>& grid_in, const DeviationVector& b,
                     const OptimumOptions& options, std::vector<GridPoint>& grid);

// Grid points whose reduced cost is below −tolerance and a local minimum along the grid (the peaks of the
// primer-vector norm), most negative first; if the local minima are all above −tolerance, every violating
// point instead.
std::vector<std::pair<double, int>> most_negative_local_minima(const std::vector<double>& rc, double tolerance);

// Best direction (unnormalised) at point j for the duals y of the equations and λ of the altitude rows:
// A_jᵀ y − Σ_r λ_r g_rj.
Eigen::VectorXd price(const Problem& p, int j, const Eigen::VectorXd& y, const Eigen::VectorXd& lam_alt);

}  // namespace gnc::rendezvous::detail
