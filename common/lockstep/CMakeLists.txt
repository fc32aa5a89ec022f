# Lockstep bookkeeping of the service graph (docs/design.md §3): the clock master's barrier and the tick pairing of
# two streams. No DDS, no clock: times are passed in.
add_library(gnc_lockstep STATIC lockstep_barrier.cpp)
target_include_directories(gnc_lockstep PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/common> $<INSTALL_INTERFACE:include/iss-gnc>)
gnc_warnings(gnc_lockstep)
