# Trajectory samples (the docs/design.md §12 CSV row) and kinematic attitude profiles over an ephemeris.
add_library(gnc_trajectory STATIC ephemeris_sampling.cpp kinematic.cpp sun_samples.cpp)
target_link_libraries(gnc_trajectory PUBLIC gnc_ephemeris gnc_thermal)
gnc_warnings(gnc_trajectory)

# Reading and writing the trajectory CSV (the only part here that touches files).
add_library(gnc_trajectory_csv STATIC csv.cpp)
target_link_libraries(gnc_trajectory_csv PUBLIC gnc_trajectory)
gnc_warnings(gnc_trajectory_csv)
