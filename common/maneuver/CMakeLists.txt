# The attitude planner's executive (DESIGN §8, §11): validates maneuver/hold/abort requests, resolves start
# times, plans and screens, and yields the reference for every control tick. No DDS: the service wraps it.
add_library(gnc_maneuver STATIC request.cpp screening.cpp executive.cpp)
target_link_libraries(gnc_maneuver PUBLIC gnc_planning_eigenaxis gnc_thermal gnc_trajectory gnc_frames)
gnc_warnings(gnc_maneuver)
