add_executable(gnc-ground main.cpp ground_client.cpp echo.cpp history.cpp topics.cpp rendezvous_command.cpp)
target_link_libraries(gnc-ground PRIVATE gnc_runtime gnc_ground_format gnc_frames gnc_cli gnc_recording nlohmann_json::nlohmann_json)
gnc_warnings(gnc-ground)
