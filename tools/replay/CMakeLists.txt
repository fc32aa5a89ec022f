# gnc-replay: a recording republished on a replay domain (docs/recording.md).
add_executable(gnc-replay main.cpp replayer.cpp)
target_link_libraries(gnc-replay PRIVATE gnc_runtime gnc_recording CLI11::CLI11 nlohmann_json::nlohmann_json)
gnc_warnings(gnc-replay)
