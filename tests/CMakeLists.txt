find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB_RECURSE deltaseek_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(deltaseek_tests ${deltaseek_test_sources} ${CMAKE_CURRENT_SOURCE_DIR}/test_paths.cpp)
target_include_directories(deltaseek_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
  ${PROJECT_SOURCE_DIR}/engine/src ${PROJECT_SOURCE_DIR}/kernels)
target_link_libraries(deltaseek_tests PRIVATE deltaseek GTest::gtest_main OpenMP::OpenMP_CXX
  nlohmann_json::nlohmann_json)
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/test_paths.cpp PROPERTIES
  COMPILE_DEFINITIONS "DELTASEEK_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\";DELTASEEK_CLI_PATH=\"$<TARGET_FILE:deltaseek_cli>\"")
add_dependencies(deltaseek_tests deltaseek_cli)
gtest_discover_tests(deltaseek_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
