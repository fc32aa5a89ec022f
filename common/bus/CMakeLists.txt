# The DDS layer: participant from the XML profiles, typed endpoints with their QoS profiles, the CDR codec for
# checkpoints, and the one place where IDL structs and domain types are converted. No service logic.
add_library(gnc_bus STATIC bus.cpp cdr_codec.cpp convert.cpp peer_authentication.cpp sample_checks.cpp security.cpp text.cpp)
target_link_libraries(gnc_bus PUBLIC gnc_idl gnc_config gnc_thermal Threads::Threads)
target_compile_definitions(gnc_bus PUBLIC GNC_DEFAULT_DDS_PROFILES="${PROJECT_SOURCE_DIR}/deploy/dds/profiles.xml")
gnc_warnings(gnc_bus)
