# Command-line helpers shared by gnc-ground and gnc-analyze (CLI11 only: no DDS, no models).
add_library(gnc_cli STATIC subcommand_hint.cpp)
target_include_directories(gnc_cli PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/common> $<INSTALL_INTERFACE:include/iss-gnc>)
target_link_libraries(gnc_cli PUBLIC CLI11::CLI11)
gnc_warnings(gnc_cli)
