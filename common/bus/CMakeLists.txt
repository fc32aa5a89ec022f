# The DDS layer: participant from the XML profiles, typed endpoints with their QoS profiles, the CDR codec for
# checkpoints, and the one place where IDL structs and domain types are converted. No service logic.
# Vectors and quaternions to and from the IDL types, and peer text made printable: no participant, also used
# offline (common/recording, common/ground_format).
add_library(gnc_wire_math STATIC wire_math.cpp text.cpp)
target_link_libraries(gnc_wire_math PUBLIC gnc_idl_types gnc_math)
gnc_warnings(gnc_wire_math)
add_library(gnc_bus STATIC bus.cpp cdr_codec.cpp convert.cpp peer_authentication.cpp sample_checks.cpp security.cpp)
target_link_libraries(gnc_bus PUBLIC gnc_wire_math gnc_idl gnc_config gnc_thermal Threads::Threads PRIVATE gnc_paths)
gnc_warnings(gnc_bus)
