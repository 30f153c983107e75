# README's MPI line, run as written (only `deltaseek-mpi` replaced by the built one's
# path, and `mpirun` found on PATH): it must work on the 2-core, root CI machine that the
# README names, so it cannot drift from what works.
#   cmake -DREADME=README.md -DMPI_CLI=build/release/deltaseek-mpi -P readme_mpi_line.cmake
file(STRINGS ${README} lines REGEX "^mpirun .*deltaseek-mpi sweep")
list(LENGTH lines count)
if(NOT count EQUAL 1)
  message(FATAL_ERROR "${README}: expected one `mpirun ... deltaseek-mpi sweep` line, found ${count}")
endif()
string(REGEX REPLACE "[ ]+#.*$" "" line "${lines}")  # a trailing shell comment
separate_arguments(args UNIX_COMMAND "${line}")
list(TRANSFORM args REPLACE "^deltaseek-mpi$" "${MPI_CLI}")
list(POP_FRONT args launcher)
find_program(MPIRUN ${launcher} REQUIRED)
message(STATUS "running: ${MPIRUN} ${args}")
execute_process(COMMAND ${MPIRUN} ${args} RESULT_VARIABLE code OUTPUT_VARIABLE out
  ERROR_VARIABLE err)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "README's line failed (${code}): ${line}\n${err}")
endif()
string(JSON command ERROR_VARIABLE json_error GET "${out}" command)
if(json_error OR NOT command STREQUAL "sweep")
  message(FATAL_ERROR "README's line printed no sweep JSON: ${json_error}\n${out}")
endif()
