# Micro-benchmarks (Google Benchmark). Not part of the test suite; run by hand.
find_package(benchmark REQUIRED)
add_executable(bench_force_compositions micro/force_compositions.cpp)
target_link_libraries(bench_force_compositions PRIVATE shear3d_physics benchmark::benchmark)
