# Test-only programs the integration tests run against the real graph (never installed).
add_executable(gnc-test-forger forger.cpp forge_rendezvous.cpp)
target_link_libraries(gnc-test-forger PRIVATE gnc_runtime nlohmann_json::nlohmann_json)
gnc_warnings(gnc-test-forger)
