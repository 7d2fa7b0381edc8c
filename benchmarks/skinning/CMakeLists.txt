# The skinning benchmark, built on its own (benchmarks are not part of the main build):
# cmake -S benchmarks/skinning -B <build> -G Ninja && ninja -C <build> skinningBenchmark
cmake_minimum_required(VERSION 3.25)
project(AquaIDSkinningBenchmarks LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

set(AQUA_ETC_DIR ${CMAKE_CURRENT_SOURCE_DIR}/../../etc)
add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/../../libraries libraries)

add_executable(skinningBenchmark skinningBenchmark.cpp)
target_include_directories(skinningBenchmark PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../../tests/skinning)
target_link_libraries(skinningBenchmark PRIVATE aquaSkinning)
