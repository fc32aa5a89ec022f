add_library(gnc_thermal STATIC alarm_tracker.cpp direction_grid.cpp sun_sample.cpp rate_window.cpp ssv_batch.cpp ssv_stream.cpp)
target_link_libraries(gnc_thermal PUBLIC gnc_math)
gnc_warnings(gnc_thermal)
