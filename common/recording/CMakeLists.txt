# Recordings of the bus (docs/recording.md): SQLite files of CDR samples, read back with Fast CDR alone. No DDS.
add_library(gnc_recording STATIC recording.cpp flown_trajectory.cpp)
target_include_directories(gnc_recording PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/common> $<INSTALL_INTERFACE:include/iss-gnc>)
target_link_libraries(gnc_recording PUBLIC gnc_idl_types gnc_wire_math gnc_trajectory SQLite::SQLite3)
gnc_warnings(gnc_recording)
