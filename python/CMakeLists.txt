# The Python module: build/python/csmp (the package: __init__.py, the stubs, _csmp.*.so).
# Use it with PYTHONPATH=build/python python3 -c "import csmp" (README "Python").
# Debian's python3 (/usr/bin/python3, whose numpy, pandas and dask tools/setup installs),
# unless Python_EXECUTABLE says otherwise.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 CONFIG QUIET)
if(NOT pybind11_FOUND)
  message(STATUS "pybind11 not found: no Python module (tools/setup installs pybind11-dev)")
  return()
endif()

set(CSMP_PYTHON_DIR ${CMAKE_BINARY_DIR}/python/csmp)
pybind11_add_module(_csmp module.cpp worker.cpp deck_files.cpp)
target_link_libraries(_csmp PRIVATE csmp_api)
set_target_properties(_csmp PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CSMP_PYTHON_DIR})
# The package's Python files beside the module, copied again at every build when they change
# (a target without outputs runs each time; copy_if_different leaves equal files alone).
set(CSMP_PYTHON_FILES __init__.py _csmp.pyi py.typed)
list(TRANSFORM CSMP_PYTHON_FILES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/csmp/)
add_custom_target(csmp_python_files ALL
  COMMAND ${CMAKE_COMMAND} -E make_directory ${CSMP_PYTHON_DIR}
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CSMP_PYTHON_FILES} ${CSMP_PYTHON_DIR}/)
add_dependencies(_csmp csmp_python_files)
set(CSMP_PYTHON ${Python_EXECUTABLE} PARENT_SCOPE)
set(CSMP_PYTHON_PATH ${CMAKE_BINARY_DIR}/python PARENT_SCOPE)
