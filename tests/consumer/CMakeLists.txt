# A project of someone else's, using the installed package:
#   cmake -S tests/consumer -B B -DCMAKE_PREFIX_PATH=PREFIX && cmake --build B
# With -DDELTASEEK_SOURCE=<checkout> it add_subdirectory()s the checkout instead, and
# checks that deltaseek leaves the parent's build type alone and adds no tests.
cmake_minimum_required(VERSION 3.25)
project(deltaseek_consumer LANGUAGES CXX)

if(DELTASEEK_SOURCE)
  set(parent_build_type "${CMAKE_BUILD_TYPE}")
  add_subdirectory(${DELTASEEK_SOURCE} deltaseek EXCLUDE_FROM_ALL)
  if(NOT "${CMAKE_BUILD_TYPE}" STREQUAL "${parent_build_type}")
    message(FATAL_ERROR "add_subdirectory(deltaseek) changed CMAKE_BUILD_TYPE to '${CMAKE_BUILD_TYPE}'")
  endif()
  if(TARGET deltaseek_tests OR DELTASEEK_BUILD_TESTS OR DELTASEEK_BUILD_BENCH)
    message(FATAL_ERROR "add_subdirectory(deltaseek) added its tests or benchmarks")
  endif()
else()
  find_package(deltaseek 0.2 REQUIRED)
endif()

add_executable(app main.cpp)
target_link_libraries(app PRIVATE deltaseek::engine)
