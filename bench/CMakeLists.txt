find_package(benchmark REQUIRED)

# One program per *_bench.cpp.
file(GLOB deltaseek_bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
foreach(source ${deltaseek_bench_sources})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/engine/src ${PROJECT_SOURCE_DIR}/kernels)
  target_link_libraries(${name} PRIVATE deltaseek benchmark::benchmark OpenMP::OpenMP_CXX)
endforeach()
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/path_bench.cpp ${CMAKE_CURRENT_SOURCE_DIR}/ifc_bench.cpp ${CMAKE_CURRENT_SOURCE_DIR}/replay_bench.cpp
  PROPERTIES COMPILE_DEFINITIONS DELTASEEK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/world_bench.cpp ${CMAKE_CURRENT_SOURCE_DIR}/sampler_bench.cpp ${CMAKE_CURRENT_SOURCE_DIR}/compare_bench.cpp
  PROPERTIES COMPILE_DEFINITIONS DELTASEEK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
