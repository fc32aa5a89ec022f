add_executable(gnc-ephemeris main.cpp ephemeris_service.cpp)
target_link_libraries(gnc-ephemeris PRIVATE gnc_runtime gnc_lockstep gnc_ephemeris gnc_config gnc_spacecraft)
gnc_warnings(gnc-ephemeris)
