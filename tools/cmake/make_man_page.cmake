# deltaseek.1 from the program's own help: help2man reads `deltaseek --help` and
# `--version`, and a COMMANDS section holds every command's --help, as printed.
#   cmake -DCLI=build/release/deltaseek -DHELP2MAN=/usr/bin/help2man -DOUTPUT=deltaseek.1
#         -P make_man_page.cmake
foreach(variable CLI HELP2MAN OUTPUT)
  if(NOT ${variable})
    message(FATAL_ERROR "make_man_page.cmake: -D${variable}=... missing")
  endif()
endforeach()

function(help_of out)
  execute_process(COMMAND ${CLI} ${ARGN} --help RESULT_VARIABLE code OUTPUT_VARIABLE text
    ERROR_VARIABLE err)
  if(NOT code EQUAL 0)
    string(REPLACE ";" " " args "${ARGN}")
    message(FATAL_ERROR "${CLI} ${args} --help failed (${code}): ${err}")
  endif()
  set(${out} "${text}" PARENT_SCOPE)
endfunction()

# The commands: the names listed under "Subcommands:" in the top-level help.
help_of(top)
string(REPLACE ";" "\\;" top "${top}")
string(REPLACE "\n" ";" lines "${top}")
set(commands)
set(in_list FALSE)
foreach(line IN LISTS lines)
  if(line MATCHES "^Subcommands:")
    set(in_list TRUE)
  elseif(in_list AND line MATCHES "^  ([a-z][a-z0-9-]*)( |$)")
    list(APPEND commands ${CMAKE_MATCH_1})
  elseif(in_list AND NOT line MATCHES "^ ")
    set(in_list FALSE)
  endif()
endforeach()
if(NOT commands)
  message(FATAL_ERROR "make_man_page.cmake: no command listed in `${CLI} --help`")
endif()

# Each command's help as preformatted roff: backslashes escaped, and lines that start
# with . or ' guarded.
set(include "[COMMANDS]\n")
foreach(command IN LISTS commands)
  help_of(text ${command})
  string(REPLACE "\\" "\\e" text "${text}")
  string(REGEX REPLACE "(^|\n)([.'])" "\\1\\\\&\\2" text "${text}")
  string(APPEND include ".SS \"deltaseek ${command}\"\n.nf\n${text}.fi\n")
endforeach()
get_filename_component(dir ${OUTPUT} DIRECTORY)
set(include_file ${dir}/deltaseek.h2m)
file(WRITE ${include_file} "${include}")

execute_process(COMMAND ${HELP2MAN} --no-info
    --name "visibility and drivable-distance engine for inspecting changes on a construction site"
    --section 1 --include ${include_file} --output ${OUTPUT}.tmp ${CLI}
  RESULT_VARIABLE code ERROR_VARIABLE err)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "help2man failed (${code}): ${err}")
endif()
file(RENAME ${OUTPUT}.tmp ${OUTPUT})
