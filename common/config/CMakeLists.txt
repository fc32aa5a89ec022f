# Loads and validates deploy/config/iss.json into the domain parameter structs (the one place that reads it).
add_library(gnc_config STATIC iss_config.cpp)
target_link_libraries(gnc_config PUBLIC gnc_ephemeris gnc_thermal nlohmann_json::nlohmann_json PRIVATE gnc_paths)
gnc_warnings(gnc_config)
