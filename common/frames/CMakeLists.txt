add_library(gnc_frames STATIC lvlh.cpp euler.cpp attitude_arg.cpp)
target_link_libraries(gnc_frames PUBLIC gnc_math)
gnc_warnings(gnc_frames)
