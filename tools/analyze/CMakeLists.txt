# gnc-analyze: the offline CLI (docs/design.md §12) over the same libraries the services use. No DDS; OpenMPI for
# the batch analyses spread over ranks (--mpi, docs/deployment.md).
set(MPI_CXX_SKIP_MPICXX ON)  # the C API only: no C++ bindings (deprecated since MPI 2.2)
find_package(MPI 3.0 REQUIRED COMPONENTS CXX)
add_executable(gnc-analyze
  main.cpp
  options.cpp
  table.cpp
  cmd_config.cpp
  cmd_ephemeris.cpp
  cmd_beta_year.cpp
  cmd_eclipse_curve.cpp
  cmd_ssv.cpp
  cmd_export.cpp
  cmd_screen_hold.cpp
  plan_args.cpp
  cmd_plan.cpp
  cmd_montecarlo.cpp
  cmd_rendezvous.cpp
  ssv_output.cpp
  mpi_batch.cpp
)
target_link_libraries(gnc-analyze PRIVATE MPI::MPI_CXX gnc_config gnc_trajectory_csv gnc_recording gnc_rendezvous_case gnc_planning_optimal gnc_cli CLI11::CLI11 nlohmann_json::nlohmann_json)
gnc_warnings(gnc-analyze)
