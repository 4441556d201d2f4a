# cmake --install: bin/shear3d, and the engine for other projects, as
#   find_package(shear3d REQUIRED)
#   target_link_libraries(app PRIVATE shear3d::engine)
# shear3d::engine links the engine's static libraries (physics, domain bisection, files, I/O, specs, code
# revision; not MPI, the hard cases or the figure pipeline) and the libraries their headers include
# (HDF5, toml++, nlohmann_json), so every installed header compiles. Headers go to include/shear3d/ in the
# engine/ layout: #include "sim/simulation.hpp". The physics library's SIMD flags stay private to it.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(shear3d_engine_libraries shear3d_physics shear3d_parallel shear3d_files shear3d_io shear3d_spec shear3d_revision)
add_library(shear3d_engine INTERFACE)
target_link_libraries(shear3d_engine INTERFACE ${shear3d_engine_libraries}
                      hdf5::hdf5 tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json)
# The headers' inline arithmetic compiled as the engine's is: never fused (results bitwise reproducible).
target_compile_options(shear3d_engine INTERFACE -ffp-contract=off)
set_target_properties(shear3d_engine PROPERTIES EXPORT_NAME engine)
add_library(shear3d::engine ALIAS shear3d_engine)

set(shear3d_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/shear3d)
install(TARGETS shear3d RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS shear3d_engine ${shear3d_engine_libraries} EXPORT shear3dTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/engine/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/shear3d
        FILES_MATCHING PATTERN "*.hpp")
install(EXPORT shear3dTargets NAMESPACE shear3d:: DESTINATION ${shear3d_cmake_dir})
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/shear3dConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/shear3dConfig.cmake INSTALL_DESTINATION ${shear3d_cmake_dir})
# 0.x: a minor version may change the API.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/shear3dConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/shear3dConfig.cmake ${PROJECT_BINARY_DIR}/shear3dConfigVersion.cmake
        DESTINATION ${shear3d_cmake_dir})
