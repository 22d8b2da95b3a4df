# Helpers shared by every layer's CMakeLists.txt.

# Compile options for veer's own code (never for dependencies).
function(veer_target_defaults target)
  target_compile_features(${target} PUBLIC cxx_std_20)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor)
  if(VEER_WARNINGS_AS_ERRORS)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
  if(VEER_SANITIZE)
    target_compile_options(${target} PRIVATE -fsanitize=${VEER_SANITIZE} -fno-omit-frame-pointer
                                             -fno-sanitize-recover=all)
    target_link_options(${target} PUBLIC -fsanitize=${VEER_SANITIZE})
  endif()
endfunction()

# veer_add_layer(NAME SOURCES file... [PUBLIC_DEPS t...] [PRIVATE_DEPS t...])
# Defines the static library veer_<NAME>, exported as veer::<NAME>.
function(veer_add_layer name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  set(target veer_${name})
  add_library(${target} STATIC ${ARG_SOURCES})
  add_library(veer::${name} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name} POSITION_INDEPENDENT_CODE ON)
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
    $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  # Private helpers shared by the layers' sources (src/common), never installed.
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(${target} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  veer_target_defaults(${target})
endfunction()

# Executables of veer (apps, tests, benchmarks) get the same options.
function(veer_add_executable name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS})
  veer_target_defaults(${name})
endfunction()

# veer_unity_build(target): compiles the target's sources in batches of 8 when VEER_UNITY_BUILD is on.
# A source that clashes with another in its batch (two files' anonymous namespaces defining the same
# name) gets SKIP_UNITY_BUILD_INCLUSION in its CMakeLists.txt and compiles on its own.
function(veer_unity_build target)
  if(VEER_UNITY_BUILD)
    set_target_properties(${target} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
  endif()
endfunction()

function(veer_install_package)
  configure_file(${PROJECT_SOURCE_DIR}/cmake/version.hpp.in ${PROJECT_BINARY_DIR}/include/veer/version.hpp @ONLY)
  install(TARGETS ${ARGN} EXPORT veerTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  # Every public header, and the layers' detail/ folders with them: public templates (geometry's
  # distance()) include those at the user's compile time. A detail/ header is not API (namespace
  # veer::<layer>::detail); private helpers stay in src/ and are never installed.
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/veer ${PROJECT_BINARY_DIR}/include/veer
          DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  set(cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/veer)
  install(EXPORT veerTargets NAMESPACE veer:: DESTINATION ${cmake_dir})
  include(CMakePackageConfigHelpers)
  configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/veerConfig.cmake.in
    ${PROJECT_BINARY_DIR}/veerConfig.cmake INSTALL_DESTINATION ${cmake_dir})
  write_basic_package_version_file(${PROJECT_BINARY_DIR}/veerConfigVersion.cmake
    COMPATIBILITY SameMinorVersion)
  install(FILES ${PROJECT_BINARY_DIR}/veerConfig.cmake ${PROJECT_BINARY_DIR}/veerConfigVersion.cmake
          DESTINATION ${cmake_dir})
endfunction()
