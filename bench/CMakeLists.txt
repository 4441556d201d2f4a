# Micro-benchmarks (Google Benchmark). Not part of the test suite; run by hand.
find_package(benchmark REQUIRED)
add_executable(bench_force_compositions micro/force_compositions.cpp)
target_link_libraries(bench_force_compositions PRIVATE shear3d_physics benchmark::benchmark)
target_compile_options(bench_force_compositions PRIVATE ${SHEAR3D_SIMD_FLAGS})
add_executable(bench_kernel_passes micro/kernel_passes.cpp)
target_link_libraries(bench_kernel_passes PRIVATE shear3d_physics benchmark::benchmark)
target_compile_options(bench_kernel_passes PRIVATE ${SHEAR3D_SIMD_FLAGS})
# The decomposition geometry for the communication model (bench/README.md): no MPI, no Google Benchmark.
add_executable(bench_decomposition decomposition_model.cpp)
target_link_libraries(bench_decomposition PRIVATE shear3d_parallel)
