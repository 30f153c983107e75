find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB_RECURSE deltaseek_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
# deltaseek-mpi's part codec needs no MPI: tested in every build.
add_executable(deltaseek_tests ${deltaseek_test_sources} ${CMAKE_CURRENT_SOURCE_DIR}/test_paths.cpp
  ${PROJECT_SOURCE_DIR}/tools/deltaseek-mpi/part_codec.cpp)
target_include_directories(deltaseek_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
  ${PROJECT_SOURCE_DIR}/engine/src ${PROJECT_SOURCE_DIR}/kernels
  ${PROJECT_SOURCE_DIR}/tools/deltaseek  # the CLI's header-only helpers (progress, text)
  ${PROJECT_SOURCE_DIR}/tools/deltaseek-mpi)
target_link_libraries(deltaseek_tests PRIVATE deltaseek GTest::gtest_main OpenMP::OpenMP_CXX yaml-cpp embree
  nlohmann_json::nlohmann_json)
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/test_paths.cpp PROPERTIES
  COMPILE_DEFINITIONS "DELTASEEK_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\";DELTASEEK_CLI_PATH=\"$<TARGET_FILE:deltaseek_cli>\"")
add_dependencies(deltaseek_tests deltaseek_cli)
gtest_discover_tests(deltaseek_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

# Every JSON output against its schema in docs/schemas/. Needs a python3 with the
# jsonschema module (Debian's python3-jsonschema, which bootstrap.sh installs).
find_program(DELTASEEK_SCHEMA_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(DELTASEEK_SCHEMA_PYTHON)
  execute_process(COMMAND ${DELTASEEK_SCHEMA_PYTHON} -c "import jsonschema"
    RESULT_VARIABLE deltaseek_jsonschema_missing OUTPUT_QUIET ERROR_QUIET)
endif()
if(DELTASEEK_SCHEMA_PYTHON AND NOT deltaseek_jsonschema_missing)
  add_test(NAME JsonSchemas.AllOutputsValidate
    COMMAND ${DELTASEEK_SCHEMA_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/schemas/validate_json_outputs.py
            $<TARGET_FILE:deltaseek_cli> ${PROJECT_SOURCE_DIR}/docs/schemas)
  set_tests_properties(JsonSchemas.AllOutputsValidate PROPERTIES TIMEOUT 600)
else()
  message(WARNING "deltaseek: python3 with jsonschema not found (apt-get install "
                  "python3-jsonschema): the JSON schema test is left out")
endif()

# Every Gazebo world `deltaseek generate world` writes parses as XML with one <model>
# per element (python3's xml.etree; PyYAML reads the ground truth's counts).
find_program(DELTASEEK_SDF_PYTHON NAMES python3)
if(DELTASEEK_SDF_PYTHON)
  execute_process(COMMAND ${DELTASEEK_SDF_PYTHON} -c "import yaml, xml.etree.ElementTree"
    RESULT_VARIABLE deltaseek_pyyaml_missing OUTPUT_QUIET ERROR_QUIET)
endif()
if(DELTASEEK_SDF_PYTHON AND NOT deltaseek_pyyaml_missing)
  add_test(NAME SdfWorlds.ParseWithOneModelPerElement
    COMMAND ${DELTASEEK_SDF_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/generate/check_sdf_worlds.py
            $<TARGET_FILE:deltaseek_cli> ${PROJECT_SOURCE_DIR}
            ${PROJECT_SOURCE_DIR}/../shared/reference/deltaseek
            ${CMAKE_CURRENT_BINARY_DIR}/sdf_worlds)
else()
  message(WARNING "deltaseek: python3 with PyYAML not found (apt-get install "
                  "python3-yaml): the SDF world test is left out")
endif()

# Every reference-schema YAML deltaseek writes (storey, 100 scenarios, ground truths,
# the ERS scenario, an import) reads back through PyYAML to the numbers written:
# Debian's python3-yaml, the PyYAML the reference's tools read these files with.
find_program(DELTASEEK_YAML_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(DELTASEEK_YAML_PYTHON)
  execute_process(COMMAND ${DELTASEEK_YAML_PYTHON} -c "import yaml"
    RESULT_VARIABLE deltaseek_system_pyyaml_missing OUTPUT_QUIET ERROR_QUIET)
endif()
if(DELTASEEK_YAML_PYTHON AND NOT deltaseek_system_pyyaml_missing)
  add_test(NAME PyYaml.GeneratedFilesReadBackAsNumbers
    COMMAND ${DELTASEEK_YAML_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/generate/check_pyyaml_reads.py
            $<TARGET_FILE:deltaseek_cli> ${PROJECT_SOURCE_DIR}
            ${PROJECT_SOURCE_DIR}/../shared/reference/deltaseek
            ${CMAKE_CURRENT_BINARY_DIR}/pyyaml_reads)
  set_tests_properties(PyYaml.GeneratedFilesReadBackAsNumbers PROPERTIES TIMEOUT 300)
else()
  message(WARNING "deltaseek: /usr/bin/python3 with PyYAML not found (apt-get install "
                  "python3-yaml): the PyYAML read-back test is left out")
endif()

# A short run of the mutation campaign (docs/hardening.md): 60 mutated cases of each
# input kind (10 of the ERS file) must all be refused or read cleanly, with no crash,
# hang, out-of-memory, garbage accepted or badly formed message.
find_program(DELTASEEK_CAMPAIGN_PYTHON NAMES python3)
if(DELTASEEK_CAMPAIGN_PYTHON)
  set(campaign_memory 4)
  if(DELTASEEK_SANITIZE)
    set(campaign_memory 0)  # ASan's shadow memory needs the whole address space
  endif()
  add_test(NAME HardeningCampaign.Smoke
    COMMAND ${DELTASEEK_CAMPAIGN_PYTHON} ${PROJECT_SOURCE_DIR}/tools/fuzz/mutation_campaign.py
            --cli $<TARGET_FILE:deltaseek_cli> --seed 9 --cases 60 --ers-cases 10
            --workers 2 --mem-gb ${campaign_memory} --quiet)
  set_tests_properties(HardeningCampaign.Smoke PROPERTIES TIMEOUT 900 RUN_SERIAL TRUE)
endif()

# A project of someone else's against the installed package (tests/consumer): install to a
# temporary prefix, build with the default flags and with -march=native, run, check the
# Hall B chassis counts and where the scenes were found; add_subdirectory() configures.
# Not in the sanitizer builds (asan preset): a consumer linking their static libraries
# would need the sanitizer runtimes too; the release build runs it.
if(NOT DELTASEEK_SANITIZE AND NOT DELTASEEK_FUZZ)
  add_test(NAME Consumer.InstalledPackage
    COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
            -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer -DCXX=${CMAKE_CXX_COMPILER}
            -DLAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER} -DCONFIG=$<CONFIG> -DSHARED=${BUILD_SHARED_LIBS}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer.cmake)
  set_tests_properties(Consumer.InstalledPackage PROPERTIES TIMEOUT 300)
endif()

# The man page (deltaseek.1, from --help by help2man at build time) lists every command.
if(TARGET deltaseek_man)
  add_test(NAME ManPage.DocumentsEveryCommand
    COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:deltaseek_cli> -DMAN=${PROJECT_BINARY_DIR}/deltaseek.1
            -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_man_page.cmake)
endif()

# The facade header stays free of report and writer code (tests/core/check_core_includes.cmake).
add_test(NAME Core.HeaderIncludesNoReportCode
  COMMAND ${CMAKE_COMMAND} -DCXX=${CMAKE_CXX_COMPILER}
          "-DINCLUDES=${PROJECT_SOURCE_DIR}/engine/include;${PROJECT_SOURCE_DIR}/kernels/include;${PROJECT_BINARY_DIR}/generated/include;${EIGEN3_INCLUDE_DIR}"
          -DHEADER=${PROJECT_SOURCE_DIR}/engine/include/deltaseek/core.h
          -P ${CMAKE_CURRENT_SOURCE_DIR}/core/check_core_includes.cmake)

# The Python module's tests (tests/python, pytest) against the module in the build tree,
# with the CLI for the cross-checks and the build folder for the install check. Skipped,
# with the reason, when the module or pytest is missing. Not in the sanitizer builds
# (the module is not built there).
if(NOT DELTASEEK_SANITIZE AND NOT DELTASEEK_FUZZ)
  set(deltaseek_python_skip "")
  if(NOT TARGET deltaseek_python)
    set(deltaseek_python_skip "${deltaseek_python_off}")
  else()
    execute_process(COMMAND ${Python_EXECUTABLE} -c "import pytest, numpy"
      RESULT_VARIABLE deltaseek_pytest_missing OUTPUT_QUIET ERROR_QUIET)
    if(NOT deltaseek_pytest_missing EQUAL 0)
      set(deltaseek_python_skip "pytest or numpy not found for ${Python_EXECUTABLE} (apt-get install python3-pytest python3-numpy)")
    endif()
  endif()
  if(deltaseek_python_skip STREQUAL "")
    add_test(NAME Python.pytest
      COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python)
    set_tests_properties(Python.pytest PROPERTIES TIMEOUT 600 ENVIRONMENT
      "PYTHONPATH=${DELTASEEK_PYTHON_DIR};PYTHONDONTWRITEBYTECODE=1;DELTASEEK_CLI=$<TARGET_FILE:deltaseek_cli>;DELTASEEK_BUILD_DIR=${PROJECT_BINARY_DIR}")
  else()
    message(STATUS "deltaseek: Python.pytest skipped: ${deltaseek_python_skip}")
    add_test(NAME Python.pytest COMMAND sh -c "echo 'skipped: ${deltaseek_python_skip}'; exit 77")
    set_tests_properties(Python.pytest PROPERTIES SKIP_RETURN_CODE 77)
  endif()
endif()

# deltaseek-mpi sweep and compare over 2 and 3 ranks on this host print what deltaseek
# sweep and compare print, and bad input is refused on every rank
# (tests/cli/mpi_sweep_check.cmake). Only when the
# build has deltaseek-mpi (the top-level CMakeLists.txt says why not). OpenMPI's mpirun
# needs --oversubscribe for more ranks than cores and --allow-run-as-root under root CI;
# -q leaves stderr to the ranks.
if(TARGET deltaseek_mpi)
  set(deltaseek_mpi_flags ${MPIEXEC_PREFLAGS})
  execute_process(COMMAND ${MPIEXEC_EXECUTABLE} --version OUTPUT_VARIABLE deltaseek_mpiexec_version
    ERROR_QUIET)
  if(deltaseek_mpiexec_version MATCHES "Open MPI|OpenRTE")
    list(APPEND deltaseek_mpi_flags -q --oversubscribe --allow-run-as-root)
  endif()
  string(JOIN " " deltaseek_mpi_flags ${deltaseek_mpi_flags})  # one argument, split again by the script
  set(deltaseek_mpi_check
    ${CMAKE_COMMAND} -DMPIEXEC=${MPIEXEC_EXECUTABLE} "-DMPIFLAGS=${deltaseek_mpi_flags}"
    -DCLI=$<TARGET_FILE:deltaseek_cli> -DMPI_CLI=$<TARGET_FILE:deltaseek_mpi>
    -DSOURCE_DIR=${PROJECT_SOURCE_DIR})
  foreach(ranks 2 3)
    add_test(NAME Mpi.Sweep${ranks}RanksPrintsWhatSweepPrints
      COMMAND ${deltaseek_mpi_check} -DMODE=match -DRANKS=${ranks}
              -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/mpi_sweep_${ranks}
              -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/mpi_sweep_check.cmake)
    set_tests_properties(Mpi.Sweep${ranks}RanksPrintsWhatSweepPrints PROPERTIES TIMEOUT 600)
    add_test(NAME Mpi.Compare${ranks}RanksPrintsWhatComparePrints
      COMMAND ${deltaseek_mpi_check} -DMODE=compare -DRANKS=${ranks}
              -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/mpi_compare_${ranks}
              -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/mpi_sweep_check.cmake)
    set_tests_properties(Mpi.Compare${ranks}RanksPrintsWhatComparePrints PROPERTIES TIMEOUT 600)
  endforeach()
  # README's own mpirun line, as written (tests/cli/readme_mpi_line.cmake).
  add_test(NAME Readme.MpiLineRunsAsWritten
    COMMAND ${CMAKE_COMMAND} -DREADME=${PROJECT_SOURCE_DIR}/README.md
            -DMPI_CLI=$<TARGET_FILE:deltaseek_mpi>
            -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/readme_mpi_line.cmake)
  set_tests_properties(Readme.MpiLineRunsAsWritten PROPERTIES TIMEOUT 600)
  add_test(NAME Mpi.SweepBadInputExitsTwoOnEveryRank
    COMMAND ${deltaseek_mpi_check} -DMODE=errors
            -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/mpi_sweep_errors
            -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/mpi_sweep_check.cmake)
  set_tests_properties(Mpi.SweepBadInputExitsTwoOnEveryRank PROPERTIES TIMEOUT 600)
endif()
