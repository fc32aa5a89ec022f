# Attitude planners (DESIGN §8). One library per planner, so the Ipopt-based OPM/TCOPM targets sit beside the
# eigenaxis baseline (and may link it for their initial guesses) without pulling Ipopt into it.
# All of them share reference_point.hpp (what a plan streams) and the gnc_spacecraft dynamics.

# Eigenaxis baseline: accelerate–coast–decelerate rotation about the eigenaxis relative to LVLH,
# inverse-dynamics torque, predicted propellant.
add_library(gnc_planning_eigenaxis STATIC maneuver_profile.cpp eigenaxis.cpp)
target_link_libraries(gnc_planning_eigenaxis PUBLIC gnc_spacecraft gnc_trajectory)
gnc_warnings(gnc_planning_eigenaxis)
