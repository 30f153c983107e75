# deltaseek-mpi against deltaseek (docs/sweep.md, "Across machines with MPI"). Run by ctest:
#   cmake -DMPIEXEC=... "-DMPIFLAGS=-q --oversubscribe" -DCLI=deltaseek -DMPI_CLI=deltaseek-mpi
#         -DSOURCE_DIR=... -DWORK_DIR=... -DMODE=match -DRANKS=2 -P mpi_sweep_check.cmake
# MODE match: `mpirun -np RANKS deltaseek-mpi sweep` prints the same JSON (but for
# "seconds") and the same table (but for the time) as `deltaseek sweep`, on stdout and
# with --out, and writes the same --matrix CSV. MODE compare: `deltaseek-mpi compare`,
# its seeds split over RANKS ranks, prints and writes what `deltaseek compare` does. MODE errors: bad input exits 2 on every rank with the one line on stderr,
# also when only one rank meets it, and writes nothing. Every run has a time limit, so a
# hang fails instead of blocking.
separate_arguments(MPIFLAGS UNIX_COMMAND "${MPIFLAGS}")
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})
# A few thousand poses of each embodiment on Hall B: 7,464 chassis and 37,320 wrist.
set(sweep sweep --sensor both --spacing 0.25 --yaws 8 --threads 1 --quiet)

# Runs a command; sets out, err and status in the caller.
function(run)
  execute_process(COMMAND ${ARGN} OUTPUT_VARIABLE output ERROR_VARIABLE error
    RESULT_VARIABLE result TIMEOUT 120)
  set(out "${output}" PARENT_SCOPE)
  set(err "${error}" PARENT_SCOPE)
  set(status "${result}" PARENT_SCOPE)
endfunction()

function(mpi ranks)
  run(${MPIEXEC} ${MPIFLAGS} -np ${ranks} ${MPI_CLI} ${ARGN})
  set(out "${out}" PARENT_SCOPE)
  set(err "${err}" PARENT_SCOPE)
  set(status "${status}" PARENT_SCOPE)
endfunction()

function(expect_ok what)
  if(NOT status EQUAL 0 OR NOT err STREQUAL "")
    message(FATAL_ERROR "${what}: exit ${status}, stderr:\n${err}")
  endif()
endfunction()

# The document without its timing: JSON's "seconds" line, the table's "in N ms".
function(untimed text variable)
  string(REGEX REPLACE "\n *\"seconds\": [^\n]*" "" text "${text}")
  string(REGEX REPLACE "occlusion rays in [0-9.]+ ms" "occlusion rays in (time)" text "${text}")
  set(${variable} "${text}" PARENT_SCOPE)
endfunction()

function(expect_same what expected actual)
  untimed("${expected}" expected)
  untimed("${actual}" actual)
  if(NOT expected STREQUAL actual)
    file(WRITE ${WORK_DIR}/expected.txt "${expected}")
    file(WRITE ${WORK_DIR}/actual.txt "${actual}")
    message(FATAL_ERROR "${what} differs: diff ${WORK_DIR}/expected.txt ${WORK_DIR}/actual.txt")
  endif()
endfunction()

# Exit 2, stdout empty, stderr exactly `line`.
function(expect_refused what line)
  if(NOT status EQUAL 2 OR NOT out STREQUAL "" OR NOT err STREQUAL "${line}\n")
    message(FATAL_ERROR "${what}: want exit 2 and the line '${line}', got exit ${status}, "
                        "stdout '${out}', stderr '${err}'")
  endif()
endfunction()

if(MODE STREQUAL "match")
  foreach(format json table)
    set(flags)
    if(format STREQUAL "json")
      set(flags --json)
    endif()
    run(${CLI} ${sweep} ${flags})
    expect_ok("deltaseek sweep (${format})")
    set(single "${out}")
    if(NOT single MATCHES "chassis" OR NOT single MATCHES "wrist")
      message(FATAL_ERROR "deltaseek sweep (${format}) printed no sweep of both sensors:\n${single}")
    endif()
    mpi(${RANKS} ${sweep} ${flags})
    expect_ok("deltaseek-mpi sweep -np ${RANKS} (${format})")
    expect_same("deltaseek-mpi sweep -np ${RANKS} (${format}) on stdout" "${single}" "${out}")
    mpi(${RANKS} ${sweep} ${flags} --out ${WORK_DIR}/out.${format})
    expect_ok("deltaseek-mpi sweep -np ${RANKS} --out (${format})")
    if(NOT out STREQUAL "")
      message(FATAL_ERROR "deltaseek-mpi sweep --out printed to stdout:\n${out}")
    endif()
    file(READ ${WORK_DIR}/out.${format} written)
    expect_same("deltaseek-mpi sweep -np ${RANKS} --out (${format})" "${single}" "${written}")
  endforeach()
  # --matrix: the same CSV, byte for byte, and no rank's rows file left beside it.
  file(MAKE_DIRECTORY ${WORK_DIR}/matrix)
  run(${CLI} ${sweep} --matrix ${WORK_DIR}/matrix/single.csv)
  expect_ok("deltaseek sweep --matrix")
  mpi(${RANKS} ${sweep} --matrix ${WORK_DIR}/matrix/mpi.csv)
  expect_ok("deltaseek-mpi sweep -np ${RANKS} --matrix")
  file(SHA256 ${WORK_DIR}/matrix/single.csv single_hash)
  file(SHA256 ${WORK_DIR}/matrix/mpi.csv mpi_hash)
  if(NOT single_hash STREQUAL mpi_hash)
    message(FATAL_ERROR "deltaseek-mpi sweep -np ${RANKS} --matrix differs: "
                        "cmp ${WORK_DIR}/matrix/single.csv ${WORK_DIR}/matrix/mpi.csv")
  endif()
  file(GLOB left ${WORK_DIR}/matrix/.*)
  if(left)
    message(FATAL_ERROR "deltaseek-mpi sweep --matrix left ${left}")
  endif()
  # More ranks than base poses (one): the empty shares add nothing.
  set(tiny sweep --room 3 0 4 1 --yaws 1 --sensor both --threads 1 --quiet --json)
  run(${CLI} ${tiny} --matrix ${WORK_DIR}/matrix/tiny.csv)
  expect_ok("deltaseek sweep of one base pose")
  set(single "${out}")
  if(NOT single MATCHES "\"distinct_poses\": 1,")
    message(FATAL_ERROR "the one-base-pose sweep has not one chassis pose:\n${single}")
  endif()
  mpi(${RANKS} ${tiny} --matrix ${WORK_DIR}/matrix/tiny-mpi.csv)
  expect_ok("deltaseek-mpi sweep -np ${RANKS} of one base pose")
  expect_same("deltaseek-mpi sweep -np ${RANKS} of one base pose" "${single}" "${out}")
  file(SHA256 ${WORK_DIR}/matrix/tiny.csv single_hash)
  file(SHA256 ${WORK_DIR}/matrix/tiny-mpi.csv mpi_hash)
  if(NOT single_hash STREQUAL mpi_hash)
    message(FATAL_ERROR "deltaseek-mpi sweep -np ${RANKS} --matrix of one base pose differs")
  endif()
  message(STATUS "deltaseek-mpi sweep over ${RANKS} ranks prints what deltaseek sweep prints")
elseif(MODE STREQUAL "errors")
  set(missing ${WORK_DIR}/missing.yaml)
  set(result ${WORK_DIR}/result.json)
  mpi(2 ${sweep} --manifest ${missing} --out ${result})
  expect_refused("a missing --manifest" "--manifest: File does not exist: ${missing}")

  # Only rank 1 meets the bad input (MPMD: each rank its own command line); rank 0
  # sweeps, then prints rank 1's line, and neither writes --out.
  run(${MPIEXEC} ${MPIFLAGS} -np 1 ${MPI_CLI} ${sweep} --out ${result} :
      -np 1 ${MPI_CLI} ${sweep} --manifest ${missing})
  expect_refused("a missing --manifest on rank 1 only" "--manifest: File does not exist: ${missing}")

  set(no_folder ${WORK_DIR}/no-such-folder)
  mpi(2 ${sweep} --matrix ${no_folder}/matrix.csv)
  expect_refused("--matrix into a missing folder"
    "${no_folder}/matrix.csv: cannot write: folder '${no_folder}' does not exist")

  # Ranks started with different options: a fault, not a hang.
  run(${MPIEXEC} ${MPIFLAGS} -np 1 ${MPI_CLI} ${sweep} --matrix ${WORK_DIR}/matrix.csv :
      -np 1 ${MPI_CLI} ${sweep})
  if(NOT status EQUAL 1 OR NOT err STREQUAL
     "deltaseek-mpi: error: the ranks were not started with the same options\n")
    message(FATAL_ERROR "ranks with different options: exit ${status}, stderr '${err}'")
  endif()
  file(GLOB left ${WORK_DIR}/matrix.csv ${WORK_DIR}/.matrix.csv*)
  if(left)
    message(FATAL_ERROR "a failed run left ${left}")
  endif()

  mpi(2 study)
  expect_refused("another command" "deltaseek-mpi runs sweep and compare; use deltaseek for study")

  mpi(2 ${sweep} --out ${no_folder}/result.json)
  expect_refused("--out into a missing folder"
    "${no_folder}/result.json: cannot write: folder '${no_folder}' does not exist")

  if(EXISTS ${result})
    message(FATAL_ERROR "a failed run wrote --out ${result}")
  endif()
  message(STATUS "deltaseek-mpi refuses bad input on every rank with one line, exit 2")
elseif(MODE STREQUAL "compare")
  # deltaseek-mpi compare over RANKS ranks, the seeds split: the same table, JSON and
  # --out folder as deltaseek compare, with random tie orders too; and the one-scenario
  # form (--manifest, --scenario), which rank 0 runs alone.
  set(storey compare --storey-seed 1 --seeds 5..9 --budget 20 --spacing 3 --threads 1)
  foreach(form "--sensors;wrist;--arm;both;--distance;both"
               "--sensors;both;--tie-break;random;--tie-seeds;3")
    foreach(format json table)
      set(flags ${form})
      if(format STREQUAL "json")
        list(APPEND flags --json)
      endif()
      run(${CLI} ${storey} ${flags} --out ${WORK_DIR}/single)
      expect_ok("deltaseek compare ${flags}")
      set(single "${out}")
      if(NOT single MATCHES "deviation-seeking")
        message(FATAL_ERROR "deltaseek compare ${flags} printed no runs:\n${single}")
      endif()
      mpi(${RANKS} ${storey} ${flags} --out ${WORK_DIR}/mpi)
      expect_ok("deltaseek-mpi compare -np ${RANKS} ${flags}")
      if(NOT out STREQUAL single)
        file(WRITE ${WORK_DIR}/expected.txt "${single}")
        file(WRITE ${WORK_DIR}/actual.txt "${out}")
        message(FATAL_ERROR "deltaseek-mpi compare -np ${RANKS} ${flags} differs: "
                            "diff ${WORK_DIR}/expected.txt ${WORK_DIR}/actual.txt")
      endif()
      file(GLOB written RELATIVE ${WORK_DIR}/single ${WORK_DIR}/single/*)
      file(GLOB written_mpi RELATIVE ${WORK_DIR}/mpi ${WORK_DIR}/mpi/*)
      if(NOT written STREQUAL written_mpi OR NOT written)
        message(FATAL_ERROR "--out folders differ: '${written}' against '${written_mpi}'")
      endif()
      foreach(name ${written})
        file(SHA256 ${WORK_DIR}/single/${name} single_hash)
        file(SHA256 ${WORK_DIR}/mpi/${name} mpi_hash)
        if(NOT single_hash STREQUAL mpi_hash)
          message(FATAL_ERROR "--out ${name} differs: diff ${WORK_DIR}/single/${name} ${WORK_DIR}/mpi/${name}")
        endif()
      endforeach()
    endforeach()
  endforeach()
  set(hall_b ${SOURCE_DIR}/scenes/hall_b)
  set(one compare --manifest ${hall_b}/nominal.yaml --scenario ${hall_b}/changes.yaml
      --budget 20 --spacing 3 --threads 1 --json)
  run(${CLI} ${one})
  expect_ok("deltaseek compare --manifest")
  set(single "${out}")
  mpi(${RANKS} ${one})
  expect_ok("deltaseek-mpi compare --manifest")
  if(NOT out STREQUAL single OR NOT single MATCHES "deviation-seeking")
    message(FATAL_ERROR "deltaseek-mpi compare -np ${RANKS} --manifest differs")
  endif()

  # Bad input: every rank with seeds meets it; ranks without seeds (here 2 seeds) agree.
  mpi(${RANKS} compare --storey-seed 1 --seeds 5..6 --planners bogus --out ${WORK_DIR}/bad)
  expect_refused("compare --planners bogus"
    "--planners: unknown 'bogus' (known: deviation-seeking, coverage, frontier, goal-directed)")
  if(EXISTS ${WORK_DIR}/bad)
    message(FATAL_ERROR "a refused compare wrote --out ${WORK_DIR}/bad")
  endif()
  message(STATUS "deltaseek-mpi compare over ${RANKS} ranks prints what deltaseek compare prints")
else()
  message(FATAL_ERROR "MODE must be match, errors or compare, got '${MODE}'")
endif()
