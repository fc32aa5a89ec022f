add_library(gnc_ephemeris STATIC geometry.cpp almanac.cpp orbit.cpp sun_model.cpp ephemeris_model.cpp)
target_link_libraries(gnc_ephemeris PUBLIC gnc_frames)
gnc_warnings(gnc_ephemeris)
