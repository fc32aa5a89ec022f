# JSON field helpers shared by the domain cores' state snapshots (header only; no files, no DDS).
add_library(gnc_snapshot INTERFACE)
target_include_directories(gnc_snapshot INTERFACE $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/common> $<INSTALL_INTERFACE:include/iss-gnc>)
target_link_libraries(gnc_snapshot INTERFACE gnc_math nlohmann_json::nlohmann_json)
