# State that survives a service restart: atomic checkpoint files and the bounded command de-duplication set.
# File I/O lives here (not in the domain libraries); no DDS.
add_library(gnc_persist STATIC checkpoint_file.cpp crc32.cpp command_dedupe.cpp slot_file.cpp)
target_include_directories(gnc_persist PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/common> $<INSTALL_INTERFACE:include/iss-gnc>)
find_package(ZLIB REQUIRED)
target_link_libraries(gnc_persist PUBLIC nlohmann_json::nlohmann_json PRIVATE ZLIB::ZLIB)
gnc_warnings(gnc_persist)
