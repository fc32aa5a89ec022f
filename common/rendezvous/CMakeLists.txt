# Rendezvous strategy planner (seed 002, docs/design.md §10): plain domain library — no files, no clock, no DDS.
add_library(gnc_rendezvous STATIC
  case_types.cpp
  reference_orbit.cpp
  linear_model.cpp
  kappa.cpp
  solve.cpp
  application_points.cpp
  search.cpp
  split.cpp
  bounds.cpp
  optimum.cpp
  optimum_problem.cpp
  optimum_solvers.cpp
  optimum_purify.cpp
  optimum_altitude.cpp
  optimum_clp.cpp
  vehicle.cpp
  finite_burn.cpp
  flight.cpp
  propagate.cpp
  retarget.cpp)
target_include_directories(gnc_rendezvous PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/common> $<INSTALL_INTERFACE:include/iss-gnc>)
target_link_libraries(gnc_rendezvous PUBLIC gnc_math Eigen3::Eigen PRIVATE PkgConfig::IPOPT PkgConfig::CLP)
gnc_warnings(gnc_rendezvous)

# Case files (JSON): the only part that reads files, used by the CLI and the tests.
add_library(gnc_rendezvous_case STATIC case_file.cpp case_planner.cpp)
target_link_libraries(gnc_rendezvous_case PUBLIC gnc_rendezvous nlohmann_json::nlohmann_json)
gnc_warnings(gnc_rendezvous_case)
