add_executable(gnc-actuator-sim main.cpp actuator_sim_service.cpp)
target_link_libraries(gnc-actuator-sim PRIVATE gnc_runtime gnc_spacecraft gnc_frames gnc_config)
gnc_warnings(gnc-actuator-sim)
