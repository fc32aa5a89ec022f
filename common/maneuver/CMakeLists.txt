# The attitude planner's executive (docs/design.md §8, §11): validates maneuver/hold/abort requests, resolves start
# times, plans and screens, and yields the reference for every control tick; OPM/TCOPM jobs for a worker thread
# (optimal_planner). No DDS: the service wraps it.
add_library(gnc_maneuver STATIC request.cpp screening.cpp executive.cpp optimal_planner.cpp)
target_link_libraries(gnc_maneuver PUBLIC gnc_planning_eigenaxis gnc_planning_optimal gnc_thermal gnc_trajectory gnc_frames
                      Threads::Threads)
gnc_warnings(gnc_maneuver)
