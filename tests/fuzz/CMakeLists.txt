# libFuzzer targets, one per loader (DELTASEEK_FUZZ=ON, clang only). Run them with
# tools/scripts/run_fuzz.sh; their regression inputs replay in the normal test suite
# (fuzz_regressions_test.cpp).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "DELTASEEK_FUZZ needs clang (libFuzzer): CXX=clang++-14")
endif()

# Coverage feedback from the loaders, not only from the target files.
foreach(library deltaseek_kernels deltaseek_engine deltaseek_study)
  target_compile_options(${library} PRIVATE -fsanitize=fuzzer-no-link)
endforeach()

# Seed corpora from the shipped files, copied at configure time.
set(fuzz_corpus ${CMAKE_CURRENT_BINARY_DIR}/corpus)
set(fuzz_seeds_manifest ${PROJECT_SOURCE_DIR}/scenes/hall_b/nominal.yaml)
set(fuzz_seeds_scenario ${PROJECT_SOURCE_DIR}/scenes/hall_b/changes.yaml)
set(fuzz_seeds_scene ${PROJECT_SOURCE_DIR}/scenes/hall_b/scene.yaml)
set(fuzz_seeds_robot ${PROJECT_SOURCE_DIR}/scenes/robots/husky_a300_ur5e.yaml)
set(fuzz_seeds_overlay ${PROJECT_SOURCE_DIR}/scenes/overlays/hall_b_fitout.yaml)
file(GLOB fuzz_seeds_step_scan ${PROJECT_SOURCE_DIR}/scenes/fixtures/ifc/*.ifc)

foreach(target manifest scenario scene robot overlay step_scan)
  add_executable(${target}_fuzz ${CMAKE_CURRENT_SOURCE_DIR}/${target}_fuzz.cpp)
  target_include_directories(${target}_fuzz PRIVATE ${PROJECT_SOURCE_DIR}/engine/src)
  target_compile_options(${target}_fuzz PRIVATE -fsanitize=fuzzer)
  target_link_options(${target}_fuzz PRIVATE -fsanitize=fuzzer)
  target_link_libraries(${target}_fuzz PRIVATE deltaseek)
  file(MAKE_DIRECTORY ${fuzz_corpus}/${target})
  file(COPY ${fuzz_seeds_${target}} DESTINATION ${fuzz_corpus}/${target})
  file(GLOB regressions ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${target}/*)
  if(regressions)
    file(COPY ${regressions} DESTINATION ${fuzz_corpus}/${target})
  endif()
endforeach()
