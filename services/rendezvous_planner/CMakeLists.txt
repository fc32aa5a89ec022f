add_executable(gnc-rendezvous-planner main.cpp rendezvous_planner_service.cpp request_sandbox.cpp held_requests.cpp)
target_link_libraries(gnc-rendezvous-planner PRIVATE gnc_runtime gnc_rendezvous_case nlohmann_json::nlohmann_json)
gnc_warnings(gnc-rendezvous-planner)
