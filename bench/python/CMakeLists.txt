# python_bench: the Python module's calls against the same C++ calls, in one program that embeds the interpreter
# CMake found (python/CMakeLists.txt) and imports the module from the build tree.
find_package(benchmark REQUIRED)
veer_add_benchmark(python_bench SOURCES bindings_bench.cpp DEPS veer::geometry veer::perception pybind11::embed)
set_target_properties(python_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
target_compile_definitions(python_bench PRIVATE VEER_PYTHON_MODULE_DIR="${PROJECT_BINARY_DIR}/python")
add_dependencies(python_bench veer_python_module)
