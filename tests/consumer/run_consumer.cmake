# The consumer test (ctest Consumer.*): installs the build to a temporary prefix, checks
# that no CLI plumbing header is installed, builds
# tests/consumer against it twice (the default flags and -march=native) and once with
# a plain compiler line from pkg-config (deltaseek.pc), runs it with
# and without DELTASEEK_DATA_DIR and checks the Hall B chassis counts and where the
# scenes were found; then configures tests/consumer with add_subdirectory() of the checkout.
#   cmake -DBUILD_DIR=... -DSOURCE_DIR=... -DWORK_DIR=... -DCXX=... [-DLAUNCHER=ccache]
#         [-DCONFIG=Release] [-DSHARED=ON] -P run_consumer.cmake
foreach(variable BUILD_DIR SOURCE_DIR WORK_DIR CXX)
  if(NOT ${variable})
    message(FATAL_ERROR "run_consumer.cmake: -D${variable}=... missing")
  endif()
endforeach()
if(NOT CONFIG)
  set(CONFIG Release)
endif()

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT code EQUAL 0)
    string(REPLACE ";" " " command "${ARGN}")
    message(FATAL_ERROR "failed (${code}): ${command}\n${out}\n${err}")
  endif()
  set(run_output "${out}" PARENT_SCOPE)
endfunction()

set(prefix ${WORK_DIR}/prefix)
file(REMOVE_RECURSE ${WORK_DIR})
run(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix} --config ${CONFIG})
foreach(file lib/cmake/deltaseek/deltaseekConfig.cmake
             lib/cmake/deltaseek/deltaseekConfigVersion.cmake
             lib/cmake/deltaseek/deltaseekTargets.cmake include/deltaseek/version.h
             include/deltaseek/kernels/types.h share/deltaseek/hall_b/scene.yaml
             share/deltaseek/robots/husky_a300_ur5e.yaml bin/deltaseek
             lib/pkgconfig/deltaseek.pc)
  if(NOT EXISTS ${prefix}/${file})
    message(FATAL_ERROR "not installed: ${file}")
  endif()
endforeach()
# The CLI's plumbing is not API: atomic file writing, build information and the part-file
# codecs live in engine/src (io/, study/) and are never installed, nor included by a
# header that is (docs/library.md, "Installing"). Nor is DS_ASSERT (kernels/assert.h).
file(GLOB_RECURSE installed_headers RELATIVE ${prefix}/include ${prefix}/include/*.h)
list(LENGTH installed_headers installed_header_count)
list(FIND installed_headers deltaseek/core.h core_index)
if(installed_header_count LESS 20 OR core_index EQUAL -1)
  message(FATAL_ERROR "only ${installed_header_count} headers in ${prefix}/include")
endif()
foreach(name atomic_file.h part_file.h sweep_parts.h comparison_part.h build_info.h
             kernels/assert.h)
  if(EXISTS ${prefix}/include/deltaseek/${name})
    message(FATAL_ERROR "installed, but CLI plumbing: include/deltaseek/${name}")
  endif()
endforeach()
foreach(header IN LISTS installed_headers)
  file(STRINGS ${prefix}/include/${header} private_includes
       REGEX "^#include [\"<](io|study|scene|core|compare|replay|generate|path|route|robot|visibility)/")
  if(private_includes)
    message(FATAL_ERROR "include/${header} includes a header that is not installed: ${private_includes}")
  endif()
endforeach()
# The JSON schemas, every one of docs/schemas.
file(GLOB schemas RELATIVE ${SOURCE_DIR}/docs/schemas ${SOURCE_DIR}/docs/schemas/*.json)
list(LENGTH schemas schema_count)
if(schema_count LESS 10)
  message(FATAL_ERROR "only ${schema_count} schemas in ${SOURCE_DIR}/docs/schemas")
endif()
foreach(schema IN LISTS schemas)
  set(file share/deltaseek/schemas/${schema})
  if(NOT EXISTS ${prefix}/${file})
    message(FATAL_ERROR "not installed: ${file}")
  endif()
endforeach()
# The man page, when the build made it (with help2man).
if(EXISTS ${BUILD_DIR}/deltaseek.1 AND NOT EXISTS ${prefix}/share/man/man1/deltaseek.1)
  message(FATAL_ERROR "not installed: share/man/man1/deltaseek.1")
endif()

set(expected "counts 30 23 0 0 10 14 16 29 of 240")
set(launcher)
if(LAUNCHER)
  set(launcher -DCMAKE_CXX_COMPILER_LAUNCHER=${LAUNCHER})
endif()
foreach(flags default native)
  set(build ${WORK_DIR}/build_${flags})
  set(cxx_flags)
  if(flags STREQUAL "native")
    set(cxx_flags -DCMAKE_CXX_FLAGS=-march=native)
  endif()
  run(${CMAKE_COMMAND} -S ${SOURCE_DIR}/tests/consumer -B ${build} -DCMAKE_BUILD_TYPE=Release
      -DCMAKE_CXX_COMPILER=${CXX} -DCMAKE_PREFIX_PATH=${prefix} ${launcher} ${cxx_flags})
  run(${CMAKE_COMMAND} --build ${build})
  # The scenes are found from the file the library was loaded from: the shared library in
  # <prefix>/lib, or (static) the executable it is linked into, here the consumer's build
  # folder, where the source tree's scenes/ is the fallback.
  unset(ENV{DELTASEEK_DATA_DIR})
  run(${build}/app)
  if(SHARED)
    set(scenes ${prefix}/share/deltaseek)
  else()
    set(scenes ${SOURCE_DIR}/scenes)
  endif()
  if(NOT run_output MATCHES "${expected}" OR NOT run_output MATCHES "scenes ${scenes}\n")
    message(FATAL_ERROR "${flags}: expected '${expected}' from ${scenes}, got:\n${run_output}")
  endif()
  message(STATUS "${flags}: ${run_output}")
  # Installed beside the package, it finds the installed scenes either way.
  file(COPY ${build}/app DESTINATION ${prefix}/bin)
  run(${prefix}/bin/app)
  if(NOT run_output MATCHES "${expected}" OR
     NOT run_output MATCHES "scenes ${prefix}/share/deltaseek\n")
    message(FATAL_ERROR "${flags}: installed app, the installed scenes not used:\n${run_output}")
  endif()
  message(STATUS "${flags}, installed: ${run_output}")
endforeach()

# DELTASEEK_DATA_DIR wins over the installed scenes.
file(COPY ${prefix}/share/deltaseek/ DESTINATION ${WORK_DIR}/data)
set(ENV{DELTASEEK_DATA_DIR} ${WORK_DIR}/data)
run(${WORK_DIR}/build_default/app)
if(NOT run_output MATCHES "scenes ${WORK_DIR}/data\n" OR NOT run_output MATCHES "${expected}")
  message(FATAL_ERROR "DELTASEEK_DATA_DIR was not used:\n${run_output}")
endif()
unset(ENV{DELTASEEK_DATA_DIR})

# pkg-config, as a Make or Meson user builds: one compiler line with
# `pkg-config --cflags --libs deltaseek` from the installed deltaseek.pc.
find_program(PKG_CONFIG NAMES pkg-config REQUIRED)
set(ENV{PKG_CONFIG_PATH} ${prefix}/lib/pkgconfig)
run(${PKG_CONFIG} --cflags --libs deltaseek)
string(STRIP "${run_output}" pc_flags)
separate_arguments(pc_flags UNIX_COMMAND "${pc_flags}")
set(rpath)
if(SHARED)
  set(rpath -Wl,-rpath,${prefix}/lib)
endif()
run(${CXX} ${SOURCE_DIR}/tests/consumer/main.cpp -o ${WORK_DIR}/app_pkgconfig ${pc_flags} ${rpath})
run(${WORK_DIR}/app_pkgconfig)
if(NOT run_output MATCHES "${expected}")
  message(FATAL_ERROR "pkg-config build: expected '${expected}', got:\n${run_output}")
endif()
message(STATUS "pkg-config: ${run_output}")
unset(ENV{PKG_CONFIG_PATH})

# add_subdirectory(): configure only (building would compile the library again).
run(${CMAKE_COMMAND} -S ${SOURCE_DIR}/tests/consumer -B ${WORK_DIR}/build_subdirectory
    -DCMAKE_CXX_COMPILER=${CXX} -DDELTASEEK_SOURCE=${SOURCE_DIR})
message(STATUS "add_subdirectory: configured")
