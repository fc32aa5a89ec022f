# Attitude planners (docs/design.md §8). One library per planner, so the Ipopt-based OPM/TCOPM targets sit beside the
# eigenaxis baseline (and may link it for their initial guesses) without pulling Ipopt into it.
# All of them share reference_point.hpp (what a plan streams) and the gnc_spacecraft dynamics.

# Eigenaxis baseline: accelerate–coast–decelerate rotation about the eigenaxis relative to LVLH,
# inverse-dynamics torque, predicted propellant.
add_library(gnc_planning_eigenaxis STATIC maneuver_profile.cpp eigenaxis.cpp)
target_link_libraries(gnc_planning_eigenaxis PUBLIC gnc_spacecraft gnc_trajectory)
gnc_warnings(gnc_planning_eigenaxis)

# Fuel-optimal OPM and thermally-constrained TCOPM (docs/design.md §8): Hermite–Simpson collocation over the
# spacecraft library's templated dynamics, exact sparse derivatives by forward AD, Ipopt (MUMPS).
add_library(gnc_planning_optimal STATIC
  optimal/optimal_request.cpp
  optimal/transcription.cpp
  optimal/sunlit_windows.cpp
  optimal/attitude_nlp.cpp
  optimal/mumps_guard.cpp
  optimal/solve_nlp.cpp
  optimal/initial_guess.cpp
  optimal/optimal_plan.cpp
  optimal/planner.cpp
  optimal/plan_screening.cpp
  optimal/monte_carlo.cpp
  optimal/batch_records.cpp)
target_link_libraries(gnc_planning_optimal PUBLIC gnc_planning_eigenaxis PkgConfig::IPOPT Threads::Threads ${CMAKE_DL_LIBS})
gnc_warnings(gnc_planning_optimal)
