cmake_minimum_required(VERSION 3.25)
project(deltaseek VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(DELTASEEK_BUILD_TESTS "Build the GoogleTest suites" ON)
option(DELTASEEK_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(DELTASEEK_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(DELTASEEK_FUZZ "Build the libFuzzer targets of tests/fuzz (clang; tools/scripts/run_fuzz.sh)" OFF)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(embree 3 REQUIRED)
find_package(assimp REQUIRED)
find_package(OpenMP REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(OpenSSL REQUIRED COMPONENTS Crypto)

add_compile_options(-Wall -Wextra -Wpedantic)
# GCC 12 reports -Wrestrict inside libstdc++ for plain string concatenation at -O2
# (GCC bug 105329, a false positive); keep the rest of the warnings on.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  add_compile_options(-Wno-restrict)
endif()
if(DELTASEEK_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# One library: the engine (engine/src) and the kernels (kernels/). Files are
# picked up by folder, so the layout is the build description.
file(GLOB_RECURSE deltaseek_sources CONFIGURE_DEPENDS
  ${PROJECT_SOURCE_DIR}/engine/src/*.cpp
  ${PROJECT_SOURCE_DIR}/kernels/cpu/*.cpp
  ${PROJECT_SOURCE_DIR}/kernels/reference/*.cpp)
add_library(deltaseek ${deltaseek_sources})
target_include_directories(deltaseek
  PUBLIC ${PROJECT_SOURCE_DIR}/engine/include ${PROJECT_SOURCE_DIR}/kernels/include
  PRIVATE ${PROJECT_SOURCE_DIR}/engine/src ${PROJECT_SOURCE_DIR}/kernels)
target_link_libraries(deltaseek
  PUBLIC Eigen3::Eigen
  PRIVATE embree OpenMP::OpenMP_CXX yaml-cpp nlohmann_json::nlohmann_json assimp::assimp)
target_compile_definitions(deltaseek PUBLIC DELTASEEK_VERSION="${PROJECT_VERSION}")
target_link_libraries(deltaseek PRIVATE OpenSSL::Crypto)
# The git commit, regenerated at every build (only engine/src/io/build_info.cpp reads it).
set(deltaseek_generated ${PROJECT_BINARY_DIR}/generated)
add_custom_target(deltaseek_commit
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DOUTPUT=${deltaseek_generated}/build_commit.h
          -P ${PROJECT_SOURCE_DIR}/tools/scripts/build_commit.cmake
  BYPRODUCTS ${deltaseek_generated}/build_commit.h
  COMMENT "")
add_dependencies(deltaseek deltaseek_commit)
target_include_directories(deltaseek PRIVATE ${deltaseek_generated})
# The source folder only where it is read, so that the other objects do not depend on
# where the tree is checked out (compiler caches share them between checkouts).
set_source_files_properties(${PROJECT_SOURCE_DIR}/engine/src/scene/scene_bundle_yaml.cpp
  PROPERTIES COMPILE_DEFINITIONS DELTASEEK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

file(GLOB deltaseek_cli_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tools/deltaseek/*.cpp)
add_executable(deltaseek_cli ${deltaseek_cli_sources})
set_target_properties(deltaseek_cli PROPERTIES OUTPUT_NAME deltaseek)
target_link_libraries(deltaseek_cli PRIVATE deltaseek CLI11::CLI11 nlohmann_json::nlohmann_json)

if(DELTASEEK_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(DELTASEEK_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(DELTASEEK_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
