# deltaseek/core.h must include no report, figure or file-writer code: preprocess it
# alone with -H (the compiler lists every header it opens) and refuse any of those.
# Run by ctest: cmake -DCXX=... -DINCLUDES="a;b" -DHEADER=... -P check_core_includes.cmake
set(flags -std=c++20 -E -H -x c++)
foreach(dir ${INCLUDES})
  list(APPEND flags -I${dir})
endforeach()
execute_process(COMMAND ${CXX} ${flags} ${HEADER} -o /dev/null
  RESULT_VARIABLE status ERROR_VARIABLE headers)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "core.h does not compile alone:\n${headers}")
endif()
# By file name, wherever it lives: the CLI plumbing (atomic_file.h, build_info.h, the part
# files) is in engine/src, not installed, and must not come back through core.h either.
set(forbidden study.h study_report.h reports.h replay_report.h manifest_writer.h
  scenario_writer.h sdf_world.h ground_truth.h file_set.h atomic_file.h build_info.h
  part_file.h sweep_parts.h comparison_part.h provenance.h)
foreach(name ${forbidden})
  string(REPLACE "." "\\." pattern "/${name}")
  if(headers MATCHES "${pattern}")
    message(FATAL_ERROR "core.h includes ${name}")
  endif()
endforeach()
if(NOT headers MATCHES "deltaseek/change_scoring.h")
  message(FATAL_ERROR "no header list from ${CXX} -H: the check would pass vacuously")
endif()
message(STATUS "core.h includes none of: ${forbidden}")
