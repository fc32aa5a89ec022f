# Cost of a service checkpoint: atomic save of a ~2 KB state with and without fsync, and of the thermal
# monitor's SSV state (full 20-min window) as JSON text and CBOR.
gnc_benchmark(bench_persist checkpoint_bench.cpp ssv_checkpoint_bench.cpp)
target_link_libraries(bench_persist PRIVATE gnc_persist gnc_thermal)
