# Cost of a service checkpoint: atomic save of a ~2 KB state with and without fsync.
gnc_benchmark(bench_persist checkpoint_bench.cpp)
target_link_libraries(bench_persist PRIVATE gnc_persist)
