# The DDS shell's shared plumbing: participant from the XML profiles, typed endpoints, shutdown handling,
# health reporting, logging, and the one place where IDL structs and domain types are converted.
add_library(gnc_bus STATIC ack.cpp bus.cpp shutdown.cpp convert.cpp service_log.cpp health.cpp service_options.cpp)
target_link_libraries(gnc_bus PUBLIC gnc_idl gnc_config gnc_thermal CLI11::CLI11 Threads::Threads)
target_compile_definitions(gnc_bus PUBLIC GNC_DEFAULT_DDS_PROFILES="${PROJECT_SOURCE_DIR}/deploy/dds/profiles.xml")
gnc_warnings(gnc_bus)
