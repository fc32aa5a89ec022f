add_executable(gnc-attitude-planner main.cpp attitude_planner_service.cpp)
target_link_libraries(gnc-attitude-planner PRIVATE gnc_runtime gnc_maneuver gnc_config)
gnc_warnings(gnc-attitude-planner)
