# How the ground tools (gnc-ground, gnc-console) show bus samples: text lines and JSON. IDL types only, no DDS.
add_library(gnc_ground_format STATIC format.cpp)
target_include_directories(gnc_ground_format PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/common> $<INSTALL_INTERFACE:include/iss-gnc>)
target_link_libraries(gnc_ground_format PUBLIC gnc_wire_math nlohmann_json::nlohmann_json)
gnc_warnings(gnc_ground_format)
