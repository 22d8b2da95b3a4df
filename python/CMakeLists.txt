# The Python module `veer`: a pybind11 extension (veer._veer) and the package around it (veer/), laid
# out in <build dir>/python/veer/ so that PYTHONPATH=<build dir>/python finds it from the build tree.
# The module is built for the interpreter CMake finds: /usr/bin/python3 unless Python3_EXECUTABLE says
# otherwise (a python3 first on PATH, e.g. pyenv's, may lack numpy or have other headers).
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Interpreter the Python module veer is built for")
endif()
# The benchmark (bench/python) embeds the interpreter: it needs libpython as well.
set(veer_python_components Interpreter Development.Module)
if(VEER_BUILD_BENCHMARKS)
  list(APPEND veer_python_components Development.Embed)
endif()
find_package(Python3 3.9 REQUIRED COMPONENTS ${veer_python_components})
find_package(pybind11 2.6 CONFIG REQUIRED)

set(veer_python_dir ${PROJECT_BINARY_DIR}/python/veer)
pybind11_add_module(veer_python_module NO_EXTRAS
  src/module.cpp src/geometry_bindings.cpp src/perception_bindings.cpp src/robot_bindings.cpp
  src/avoidance_bindings.cpp)
set_target_properties(veer_python_module PROPERTIES
  OUTPUT_NAME _veer LIBRARY_OUTPUT_DIRECTORY ${veer_python_dir})
target_link_libraries(veer_python_module PRIVATE veer::veer)
veer_target_defaults(veer_python_module)
# The HTML replay writer lives with the command-line tool; simulate(html=...) uses it when it is built.
if(TARGET veer_replay_html)
  set_target_properties(veer_replay_html PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_link_libraries(veer_python_module PRIVATE veer_replay_html)
  target_compile_definitions(veer_python_module PRIVATE VEER_PYTHON_HTML=1)
endif()

# The pure-Python part of the package (and its type stub) beside the extension.
set(package_files __init__.py __init__.pyi py.typed)
foreach(file IN LISTS package_files)
  configure_file(veer/${file} ${veer_python_dir}/${file} COPYONLY)
endforeach()

# Installed under the prefix's site directory for this interpreter: lib/python3.11/dist-packages on Debian (whose
# default scheme, posix_local, writes the /usr/local of its own prefix as a leading "local/", dropped here), so
# that a /usr/local install is on the system python3's path.
execute_process(
  COMMAND ${Python3_EXECUTABLE} -c
          "import sysconfig; p = sysconfig.get_path('platlib', vars={'base': '', 'platbase': ''}).lstrip('/'); print(p.removeprefix('local/'))"
  OUTPUT_VARIABLE veer_python_site OUTPUT_STRIP_TRAILING_WHITESPACE)
set(VEER_PYTHON_INSTALL_DIR ${veer_python_site} CACHE PATH "Install directory of the Python package, under the prefix")
install(TARGETS veer_python_module LIBRARY DESTINATION ${VEER_PYTHON_INSTALL_DIR}/veer)
foreach(file IN LISTS package_files)
  install(FILES veer/${file} DESTINATION ${VEER_PYTHON_INSTALL_DIR}/veer)
endforeach()

# pytest (tests/python) with the same interpreter, in the release and debug passes (label python). The tests
# compare the bindings with the veer tool's answers on the same input.
if(VEER_BUILD_TESTS)
  set(pytest_env "PYTHONPATH=${PROJECT_BINARY_DIR}/python" "MPLBACKEND=Agg" "VEER_SHARED_DATA_DIR=${VEER_SHARED_DATA_DIR}")
  if(TARGET veer)
    list(APPEND pytest_env "VEER_CLI=$<TARGET_FILE:veer>")
  endif()
  add_test(NAME python.pytest
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/tests/python
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(python.pytest PROPERTIES LABELS python ENVIRONMENT "${pytest_env}")
endif()

# The benchmark of the bindings against the C++ calls (bench/python), beside the other bench programs.
if(VEER_BUILD_BENCHMARKS)
  add_subdirectory(${PROJECT_SOURCE_DIR}/bench/python ${PROJECT_BINARY_DIR}/bench/python)
endif()
