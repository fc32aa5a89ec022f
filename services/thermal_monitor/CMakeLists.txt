add_executable(gnc-thermal-monitor main.cpp thermal_monitor_service.cpp)
target_link_libraries(gnc-thermal-monitor PRIVATE gnc_runtime gnc_lockstep gnc_thermal gnc_config)
gnc_warnings(gnc-thermal-monitor)
