# Micro-benchmarks of the hot kernels (Google Benchmark). Whole-scene throughput against
# the peers is scripts/bench/dem.sh; these isolate one kernel each.
find_package(benchmark REQUIRED)
add_executable(bench_contact_laws bench_contact_laws.cpp)
target_link_libraries(bench_contact_laws PRIVATE kerf_contact benchmark::benchmark_main)
kerf_set_flags(bench_contact_laws)
