add_executable(gnc-record main.cpp flight_recorder.cpp)
target_link_libraries(gnc-record PRIVATE gnc_runtime gnc_recording)
gnc_warnings(gnc-record)
