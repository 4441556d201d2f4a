# A project outside shear3d using its installed engine (tests/install/test_install.sh builds it against
# `cmake --install` output). CONSUMER_EXTRA_SOURCES: more sources to compile (the test adds one including
# every installed header).
cmake_minimum_required(VERSION 3.25)
project(shear3d_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(shear3d 0.1 REQUIRED)
add_executable(consumer main.cpp ${CONSUMER_EXTRA_SOURCES})
target_link_libraries(consumer PRIVATE shear3d::engine)
