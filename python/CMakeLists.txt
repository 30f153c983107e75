# The Python package `deltaseek` (docs/python.md): deltaseek/__init__.py, the stubs and the
# extension deltaseek/_core, laid out in ${PROJECT_BINARY_DIR}/python so that
# PYTHONPATH=build/release/python imports it from the build tree, and installed to
# ${DELTASEEK_PYTHON_INSTALL_DIR}/deltaseek.
set(DELTASEEK_PYTHON_DIR ${PROJECT_BINARY_DIR}/python CACHE INTERNAL "PYTHONPATH of the build tree")
# Debian's python3 reads <prefix>/lib/python3/dist-packages for /usr and /usr/local alike
# (not the multiarch libdir), so the default is that, relative to the prefix.
set(DELTASEEK_PYTHON_INSTALL_DIR lib/python3/dist-packages CACHE STRING
  "Where `cmake --install` puts the Python package deltaseek, relative to the prefix")

# NO_EXTRAS: no LTO or strip (the module is glue over a library built without LTO).
pybind11_add_module(deltaseek_python MODULE NO_EXTRAS ${CMAKE_CURRENT_SOURCE_DIR}/deltaseek_module.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/arguments.cpp)
set_target_properties(deltaseek_python PROPERTIES OUTPUT_NAME _core
  LIBRARY_OUTPUT_DIRECTORY ${DELTASEEK_PYTHON_DIR}/deltaseek$<0:>)
target_link_libraries(deltaseek_python PRIVATE deltaseek::engine)
# With -DBUILD_SHARED_LIBS=ON the installed module finds the installed libraries from
# where it lies (the build tree uses CMake's build RPATH).
if(NOT IS_ABSOLUTE ${DELTASEEK_PYTHON_INSTALL_DIR})
  file(RELATIVE_PATH deltaseek_module_to_libs /${DELTASEEK_PYTHON_INSTALL_DIR}/deltaseek
    /${CMAKE_INSTALL_LIBDIR})
  set_target_properties(deltaseek_python PROPERTIES INSTALL_RPATH "$ORIGIN/${deltaseek_module_to_libs}")
endif()

foreach(file __init__.py __init__.pyi py.typed)
  configure_file(deltaseek/${file} ${DELTASEEK_PYTHON_DIR}/deltaseek/${file} COPYONLY)
endforeach()
# Where the installed package finds the installed scenes (the extension links the static
# library, so the library's own lookup, relative to the file it lives in, would look
# beside dist-packages): __init__.py sets DELTASEEK_DATA_DIR from this when it is unset.
# The build tree has none: there the library falls back to the source tree's scenes/.
set(deltaseek_data_from_package "None")
configure_file(deltaseek/_install.py.in ${DELTASEEK_PYTHON_DIR}/deltaseek/_install.py @ONLY)
if(IS_ABSOLUTE ${DELTASEEK_PYTHON_INSTALL_DIR})
  set(deltaseek_data_from_package "\"${CMAKE_INSTALL_PREFIX}/${DELTASEEK_INSTALL_DATADIR}\"")
else()
  file(RELATIVE_PATH deltaseek_relative /${DELTASEEK_PYTHON_INSTALL_DIR}/deltaseek
    /${DELTASEEK_INSTALL_DATADIR})
  set(deltaseek_data_from_package "\"${deltaseek_relative}\"")
endif()
configure_file(deltaseek/_install.py.in ${CMAKE_CURRENT_BINARY_DIR}/install/_install.py @ONLY)

install(TARGETS deltaseek_python LIBRARY DESTINATION ${DELTASEEK_PYTHON_INSTALL_DIR}/deltaseek
  COMPONENT python)
install(FILES deltaseek/__init__.py deltaseek/__init__.pyi deltaseek/py.typed
  ${CMAKE_CURRENT_BINARY_DIR}/install/_install.py
  DESTINATION ${DELTASEEK_PYTHON_INSTALL_DIR}/deltaseek COMPONENT python)
