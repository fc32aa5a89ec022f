# One process per folder (docs/design.md §2); each is a thin DDS shell over the libraries in common/.
add_subdirectory(ephemeris)
add_subdirectory(ground)
add_subdirectory(thermal_monitor)
add_subdirectory(actuator_sim)
add_subdirectory(attitude_planner)
add_subdirectory(rendezvous_planner)
add_subdirectory(recorder)
add_subdirectory(console)
