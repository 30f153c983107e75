cmake_minimum_required(VERSION 3.25)
project(deltaseek VERSION 0.2.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# Only when deltaseek is the project being built: a parent that add_subdirectory()s it
# keeps its own build type and does not get our tests or benchmarks.
if(PROJECT_IS_TOP_LEVEL AND NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(DELTASEEK_BUILD_TESTS "Build the GoogleTest suites" ${PROJECT_IS_TOP_LEVEL})
option(DELTASEEK_BUILD_BENCH "Build the Google Benchmark programs" ${PROJECT_IS_TOP_LEVEL})
option(DELTASEEK_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(DELTASEEK_FUZZ "Build the libFuzzer targets of tests/fuzz (clang; tools/scripts/run_fuzz.sh)" OFF)
option(DELTASEEK_PYTHON "Build the Python module when pybind11 is found (docs/python.md)" ON)
option(DELTASEEK_MPI "Build deltaseek-mpi when an MPI implementation is found (docs/sweep.md)" ON)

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
  # DS_ASSERT (kernels/include/deltaseek/kernels/assert.h) is on in the sanitizer builds
  # and compiled out everywhere else (Release, Debug): docs/style.md, "Invariants are asserted".
  add_compile_definitions(DELTASEEK_ASSERTS=1)
endif()

# Three libraries, each with its usage requirements (docs/library.md):
#   deltaseek::kernels  kernels/            ray casting (Embree and OpenMP private)
#   deltaseek::engine   engine/src/<module> scene, robot, visibility, path, route, generate,
#                                           replay (yaml-cpp, assimp, OpenSSL private)
#   deltaseek::study    engine/src/study    reports and figures (nlohmann-json private)
# Files are picked up by folder, so the layout is the build description. Includes only
# point down: study -> engine -> kernels.
set(deltaseek_generated ${PROJECT_BINARY_DIR}/generated)
configure_file(${PROJECT_SOURCE_DIR}/engine/include/deltaseek/version.h.in
  ${deltaseek_generated}/include/deltaseek/version.h @ONLY)

function(deltaseek_library target alias)
  add_library(${target} ${ARGN})
  add_library(deltaseek::${alias} ALIAS ${target})
  set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME ${alias}
    VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}
    INSTALL_RPATH "$ORIGIN")  # shared: each finds the others beside it when installed
  target_compile_features(${target} PUBLIC cxx_std_20)
endfunction()

file(GLOB_RECURSE deltaseek_kernels_sources CONFIGURE_DEPENDS
  ${PROJECT_SOURCE_DIR}/kernels/cpu/*.cpp ${PROJECT_SOURCE_DIR}/kernels/reference/*.cpp)
deltaseek_library(deltaseek_kernels kernels ${deltaseek_kernels_sources})
target_include_directories(deltaseek_kernels
  PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/kernels/include> $<INSTALL_INTERFACE:include>
  PRIVATE ${PROJECT_SOURCE_DIR}/kernels)
target_link_libraries(deltaseek_kernels PUBLIC Eigen3::Eigen PRIVATE embree OpenMP::OpenMP_CXX)
# Eigen aligns fixed-size types (Vector4d, Matrix4d, Isometry3d) to the widest SIMD
# register the compiler targets: 16 bytes for x86-64's SSE2 baseline, 64 with
# -march=native on an AVX-512 machine, so a consumer built with other SIMD flags would see
# other sizes of Element or SensorPose (400 against 512 bytes) and other heap alignment.
# Pin 16, the baseline, for every target that uses these headers: the library's own layout
# and code stay as they were and any consumer's flags give the same layout.
# Eigen's heap allocation follows the compiler's ideal alignment, not the pinned one: with
# AVX it would over-allocate and free through its own offset, with SSE2 it uses malloc, so
# a matrix allocated by the library and freed by a user built with -mavx crashes. On 64-bit
# systems malloc aligns to 16 already: say so, and every side uses malloc and free.
target_compile_definitions(deltaseek_kernels PUBLIC EIGEN_MAX_ALIGN_BYTES=16)
if(CMAKE_SIZEOF_VOID_P EQUAL 8)
  target_compile_definitions(deltaseek_kernels PUBLIC EIGEN_MALLOC_ALREADY_ALIGNED=1)
endif()

set(deltaseek_engine_modules io scene robot visibility path route generate replay compare core)
set(deltaseek_engine_sources)
foreach(module ${deltaseek_engine_modules})
  file(GLOB_RECURSE module_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/engine/src/${module}/*.cpp)
  list(APPEND deltaseek_engine_sources ${module_sources})
endforeach()
# The replay report and its figure are study code (they write reports), kept beside replay.
list(FILTER deltaseek_engine_sources EXCLUDE REGEX "/replay/(replay_report|figure_[a-z_]+)\\.cpp$")
# So are the comparison's figures.
list(FILTER deltaseek_engine_sources EXCLUDE REGEX "/compare/figure_[a-z_]+\\.cpp$")
deltaseek_library(deltaseek_engine engine ${deltaseek_engine_sources})
target_include_directories(deltaseek_engine
  PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/engine/include>
         $<BUILD_INTERFACE:${deltaseek_generated}/include> $<INSTALL_INTERFACE:include>
  PRIVATE ${PROJECT_SOURCE_DIR}/engine/src ${deltaseek_generated})
target_link_libraries(deltaseek_engine
  PUBLIC deltaseek_kernels Eigen3::Eigen
  PRIVATE OpenMP::OpenMP_CXX yaml-cpp assimp::assimp OpenSSL::Crypto)

file(GLOB_RECURSE deltaseek_study_sources CONFIGURE_DEPENDS
  ${PROJECT_SOURCE_DIR}/engine/src/study/*.cpp
  ${PROJECT_SOURCE_DIR}/engine/src/replay/replay_report.cpp
  ${PROJECT_SOURCE_DIR}/engine/src/replay/figure_*.cpp
  ${PROJECT_SOURCE_DIR}/engine/src/compare/figure_*.cpp)
deltaseek_library(deltaseek_study study ${deltaseek_study_sources})
target_include_directories(deltaseek_study PRIVATE ${PROJECT_SOURCE_DIR}/engine/src)
target_link_libraries(deltaseek_study PUBLIC deltaseek_engine
  PRIVATE OpenMP::OpenMP_CXX nlohmann_json::nlohmann_json)

# The name the CLI, the tests and the benchmarks link: all three libraries.
add_library(deltaseek INTERFACE)
target_link_libraries(deltaseek INTERFACE deltaseek_study deltaseek_engine deltaseek_kernels)

# The git commit, regenerated at every build (only engine/src/io/build_info.cpp reads it).
add_custom_target(deltaseek_commit
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DOUTPUT=${deltaseek_generated}/build_commit.h
          -P ${PROJECT_SOURCE_DIR}/tools/scripts/build_commit.cmake
  BYPRODUCTS ${deltaseek_generated}/build_commit.h
  COMMENT "")
add_dependencies(deltaseek_engine deltaseek_commit)
# The source folder only where it is read, so that the other objects do not depend on
# where the tree is checked out (compiler caches share them between checkouts).
# The shipped scenes are found at run time: $DELTASEEK_DATA_DIR, else the installed
# <prefix>/share/deltaseek relative to the library (or the executable a static library is
# linked into), else the source tree's scenes/ (the build tree).
include(GNUInstallDirs)
set(DELTASEEK_INSTALL_DATADIR ${CMAKE_INSTALL_DATADIR}/deltaseek)
set(DELTASEEK_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/deltaseek)
file(RELATIVE_PATH deltaseek_lib_to_data /${CMAKE_INSTALL_LIBDIR} /${DELTASEEK_INSTALL_DATADIR})
set_source_files_properties(${PROJECT_SOURCE_DIR}/engine/src/scene/scene_bundle_yaml.cpp
  PROPERTIES COMPILE_DEFINITIONS
  "DELTASEEK_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\";DELTASEEK_LIB_TO_DATA=\"${deltaseek_lib_to_data}\"")
target_link_libraries(deltaseek_engine PRIVATE ${CMAKE_DL_LIBS})

# The commands, compiled once for deltaseek and deltaseek-mpi. An object library, not a
# static one: each command registers itself from a static initialiser, which a static
# library's linker would drop.
file(GLOB deltaseek_cli_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tools/deltaseek/*.cpp)
list(REMOVE_ITEM deltaseek_cli_sources ${PROJECT_SOURCE_DIR}/tools/deltaseek/main.cpp)
add_library(deltaseek_cli_commands OBJECT ${deltaseek_cli_sources})
target_include_directories(deltaseek_cli_commands PUBLIC ${PROJECT_SOURCE_DIR}/tools/deltaseek
  # The CLI's plumbing headers (io/atomic_file.h, io/build_info.h, study/*_part*.h):
  # engine/src, never installed.
  PRIVATE ${PROJECT_SOURCE_DIR}/engine/src)
target_link_libraries(deltaseek_cli_commands
  PUBLIC deltaseek CLI11::CLI11 PRIVATE nlohmann_json::nlohmann_json)
add_executable(deltaseek_cli ${PROJECT_SOURCE_DIR}/tools/deltaseek/main.cpp)
set_target_properties(deltaseek_cli PROPERTIES OUTPUT_NAME deltaseek)
target_link_libraries(deltaseek_cli PRIVATE deltaseek_cli_commands)

# Install: the libraries, the public headers, the CLI, the shipped scenes and the CMake
# package (find_package(deltaseek 0.2); docs/library.md).
install(TARGETS deltaseek_kernels deltaseek_engine deltaseek_study EXPORT deltaseekTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
set_target_properties(deltaseek_cli PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
install(TARGETS deltaseek_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# deltaseek-mpi (tools/deltaseek-mpi, docs/sweep.md "Across machines with MPI"): the
# sweep split over MPI ranks, when an MPI implementation with its C++ compiler wrapper
# is found. Only this executable links MPI. Not in the sanitizer builds: OpenMPI's
# start-up leaks are reported by LeakSanitizer. deltaseek_mpi_off says why not, for the
# message and tests/CMakeLists.txt.
set(deltaseek_mpi_off "")
if(NOT DELTASEEK_MPI)
  set(deltaseek_mpi_off "DELTASEEK_MPI=OFF")
elseif(DELTASEEK_SANITIZE OR DELTASEEK_FUZZ)
  set(deltaseek_mpi_off "sanitizer build")
else()
  set(MPI_CXX_SKIP_MPICXX ON)  # the C API only, not the deprecated C++ bindings
  find_package(MPI COMPONENTS CXX)
  if(MPI_CXX_FOUND)
    file(GLOB deltaseek_mpi_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tools/deltaseek-mpi/*.cpp)
    add_executable(deltaseek_mpi ${deltaseek_mpi_sources})
    set_target_properties(deltaseek_mpi PROPERTIES OUTPUT_NAME deltaseek-mpi
      INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
    target_link_libraries(deltaseek_mpi PRIVATE deltaseek_cli_commands MPI::MPI_CXX)
    target_include_directories(deltaseek_mpi PRIVATE ${PROJECT_SOURCE_DIR}/engine/src)
    install(TARGETS deltaseek_mpi RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  else()
    set(deltaseek_mpi_off "no MPI found; apt-get install libopenmpi-dev openmpi-bin")
  endif()
endif()
if(deltaseek_mpi_off)
  message(STATUS "deltaseek: MPI support off (${deltaseek_mpi_off})")
endif()
install(DIRECTORY ${PROJECT_SOURCE_DIR}/engine/include/deltaseek
  ${PROJECT_SOURCE_DIR}/kernels/include/deltaseek ${deltaseek_generated}/include/deltaseek
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.h"
  REGEX "/kernels/assert\\.h$" EXCLUDE)  # DS_ASSERT: the libraries' own, no API
install(DIRECTORY ${PROJECT_SOURCE_DIR}/scenes/hall_b ${PROJECT_SOURCE_DIR}/scenes/robots
  ${PROJECT_SOURCE_DIR}/scenes/overlays DESTINATION ${DELTASEEK_INSTALL_DATADIR})
install(EXPORT deltaseekTargets NAMESPACE deltaseek:: DESTINATION ${DELTASEEK_INSTALL_CMAKEDIR})
include(CMakePackageConfigHelpers)
if(BUILD_SHARED_LIBS)
  set(deltaseek_static FALSE)
else()
  set(deltaseek_static TRUE)
endif()
configure_package_config_file(${PROJECT_SOURCE_DIR}/tools/cmake/deltaseekConfig.cmake.in
  ${PROJECT_BINARY_DIR}/deltaseekConfig.cmake INSTALL_DESTINATION ${DELTASEEK_INSTALL_CMAKEDIR})
# 0.x: a minor release may change the API, so 0.2 accepts 0.2.* only.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/deltaseekConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/deltaseekConfig.cmake
  ${PROJECT_BINARY_DIR}/deltaseekConfigVersion.cmake DESTINATION ${DELTASEEK_INSTALL_CMAKEDIR})

# The JSON schemas of every output (docs/schemas) beside the data:
# <prefix>/share/deltaseek/schemas.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/schemas/ DESTINATION ${DELTASEEK_INSTALL_DATADIR}/schemas
  FILES_MATCHING PATTERN "*.json")

# deltaseek.pc for pkg-config users (Meson, Make), beside the CMake package: the three
# libraries and the definitions the CMake targets carry. Static libraries need their
# link dependencies with every `pkg-config --libs`, so they are public there; a shared
# build keeps them private (Requires.private, Libs.private).
set(deltaseek_pc_defines "-DEIGEN_MAX_ALIGN_BYTES=16")
if(CMAKE_SIZEOF_VOID_P EQUAL 8)
  string(APPEND deltaseek_pc_defines " -DEIGEN_MALLOC_ALREADY_ALIGNED=1")
endif()
set(deltaseek_pc_link_requires "yaml-cpp assimp libcrypto")
set(deltaseek_pc_link_libs "-lembree3 ${OpenMP_CXX_FLAGS}")
if(BUILD_SHARED_LIBS)
  set(deltaseek_pc_requires "eigen3")
  set(deltaseek_pc_requires_private "${deltaseek_pc_link_requires}")
  set(deltaseek_pc_libs "")
  set(deltaseek_pc_libs_private "${deltaseek_pc_link_libs}")
else()
  set(deltaseek_pc_requires "eigen3 ${deltaseek_pc_link_requires}")
  set(deltaseek_pc_requires_private "")
  set(deltaseek_pc_libs "${deltaseek_pc_link_libs}")
  set(deltaseek_pc_libs_private "")
endif()
file(RELATIVE_PATH deltaseek_pc_to_prefix /${CMAKE_INSTALL_LIBDIR}/pkgconfig /)
string(REGEX REPLACE "/$" "" deltaseek_pc_to_prefix "${deltaseek_pc_to_prefix}")
configure_file(${PROJECT_SOURCE_DIR}/tools/cmake/deltaseek.pc.in
  ${PROJECT_BINARY_DIR}/deltaseek.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/deltaseek.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

# deltaseek.1, the man page, from `deltaseek --help` and every command's --help
# (tools/cmake/make_man_page.cmake), with Debian's help2man; without it the build leaves
# the man page out and says so.
find_program(DELTASEEK_HELP2MAN help2man)
if(DELTASEEK_HELP2MAN)
  add_custom_command(OUTPUT ${PROJECT_BINARY_DIR}/deltaseek.1
    COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:deltaseek_cli> -DHELP2MAN=${DELTASEEK_HELP2MAN}
            -DOUTPUT=${PROJECT_BINARY_DIR}/deltaseek.1
            -P ${PROJECT_SOURCE_DIR}/tools/cmake/make_man_page.cmake
    DEPENDS deltaseek_cli ${PROJECT_SOURCE_DIR}/tools/cmake/make_man_page.cmake
    COMMENT "Man page deltaseek.1 from --help")
  add_custom_target(deltaseek_man ALL DEPENDS ${PROJECT_BINARY_DIR}/deltaseek.1)
  install(FILES ${PROJECT_BINARY_DIR}/deltaseek.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
else()
  message(STATUS "deltaseek: man page deltaseek.1 left out (help2man not found; "
                 "apt-get install help2man)")
endif()

# The Python module `deltaseek` (python/, docs/python.md): when pybind11 and a python3 with
# its development files are found. Not in the sanitizer builds: python3 cannot load a
# module that needs the sanitizer runtimes.
# deltaseek_python_off says why not, for the message and tests/CMakeLists.txt's skip.
set(deltaseek_python_off "")
if(NOT DELTASEEK_PYTHON)
  set(deltaseek_python_off "DELTASEEK_PYTHON=OFF")
elseif(DELTASEEK_SANITIZE OR DELTASEEK_FUZZ)
  set(deltaseek_python_off "sanitizer build")
else()
  # The first python3 that has numpy (the module's run-time need): a pyenv or venv
  # python3 first on PATH may lack it while Debian's /usr/bin/python3 has it.
  if(NOT Python_EXECUTABLE)
    find_program(deltaseek_path_python3 NAMES python3)
    foreach(candidate ${deltaseek_path_python3} /usr/bin/python3)
      execute_process(COMMAND ${candidate} -c "import numpy"
        RESULT_VARIABLE deltaseek_numpy_missing OUTPUT_QUIET ERROR_QUIET)
      if(deltaseek_numpy_missing EQUAL 0)
        set(Python_EXECUTABLE ${candidate} CACHE FILEPATH "python3 of the deltaseek module")
        break()
      endif()
    endforeach()
  endif()
  find_package(Python 3.8 COMPONENTS Interpreter Development.Module)
  if(Python_FOUND)
    set(PYBIND11_FINDPYTHON ON)
    find_package(pybind11 2.6 CONFIG)
  endif()
  if(pybind11_FOUND)
    add_subdirectory(python)
  elseif(Python_FOUND)
    set(deltaseek_python_off "pybind11 not found; apt-get install python3-pybind11")
  else()
    set(deltaseek_python_off
      "pybind11 not found: no python3 with its development files; apt-get install python3-dev")
  endif()
endif()
if(deltaseek_python_off)
  message(STATUS "deltaseek: Python module off (${deltaseek_python_off})")
endif()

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
