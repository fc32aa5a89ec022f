add_library(gnc_thermal STATIC alarm_tracker.cpp direction_grid.cpp sun_sample.cpp rate_window.cpp ssv_batch.cpp ssv_stream.cpp
  alarm_tracker_snapshot.cpp ssv_monitor_snapshot.cpp)
target_link_libraries(gnc_thermal PUBLIC gnc_math gnc_snapshot)
gnc_warnings(gnc_thermal)
