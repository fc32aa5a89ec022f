# gnc-analyze: the offline CLI (docs/design.md §12) over the same libraries the services use. No DDS.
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
  cmd_plan.cpp
  cmd_rendezvous.cpp
  ssv_output.cpp
)
target_link_libraries(gnc-analyze PRIVATE gnc_config gnc_trajectory_csv gnc_recording gnc_rendezvous_case gnc_planning_optimal gnc_cli CLI11::CLI11 nlohmann_json::nlohmann_json)
gnc_warnings(gnc-analyze)
