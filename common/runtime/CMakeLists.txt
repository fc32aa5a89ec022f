# The service runtime every service is a thin shell over: options and main(), log, shutdown, health, ack
# lifecycle, bounded persistent command de-duplication, checkpoint/restore, liveliness, the run loop, and the
# topology file the endpoints are checked against. Built on the DDS layer (common/bus) and common/persist.
add_library(gnc_runtime STATIC ack.cpp fault_injection.cpp health.cpp memory_policy.cpp refusals.cpp service_log.cpp service_options.cpp service_runtime.cpp shutdown.cpp systemd_notify.cpp topology.cpp)
# sd_notify: readiness and the watchdog of the installed systemd units (Debian libsystemd-dev).
pkg_check_modules(LIBSYSTEMD REQUIRED IMPORTED_TARGET libsystemd)
target_link_libraries(gnc_runtime PUBLIC gnc_bus gnc_persist gnc_config gnc_paths CLI11::CLI11 nlohmann_json::nlohmann_json Threads::Threads
                      PRIVATE PkgConfig::LIBSYSTEMD)
gnc_warnings(gnc_runtime)
