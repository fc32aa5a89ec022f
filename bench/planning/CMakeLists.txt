gnc_benchmark(bench_optimal_planner optimal_planner_bench.cpp)
target_link_libraries(bench_optimal_planner PRIVATE gnc_planning_optimal)
# Diagnostic: propellant breakdown of a plan flown closed loop (feed-forward vs feedback, actuator variants).
add_executable(planning_closed_loop_gap closed_loop_gap.cpp)
target_link_libraries(planning_closed_loop_gap PRIVATE gnc_planning_optimal)
gnc_warnings(planning_closed_loop_gap)
# Diagnostic: TCOPM time and result vs the continuation schedule.
add_executable(planning_tcopm_steps tcopm_steps.cpp)
target_link_libraries(planning_tcopm_steps PRIVATE gnc_planning_optimal)
gnc_warnings(planning_tcopm_steps)
