cmake_minimum_required(VERSION 3.22)
project(kicker VERSION 0.1.0 LANGUAGES CXX)

# Kicker: a MuJoCo table-soccer simulator, MDP environments and an ADP agent
# for the StarKick robot. Folders as in DESIGN.md; one library per folder.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(KICKER_BUILD_TESTS "Build the GoogleTest suite" ON)
option(KICKER_BUILD_BENCHMARKS "Build the benchmarks" ON)
option(KICKER_WERROR "Treat warnings in project code as errors" ON)

include(GNUInstallDirs)
include(cmake/sanitizers.cmake)

find_package(mujoco REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.9 REQUIRED)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs videoio calib3d)
find_library(OSMESA_LIBRARY NAMES OSMesa REQUIRED)
find_path(OSMESA_INCLUDE_DIR GL/osmesa.h REQUIRED)
find_package(Threads REQUIRED)

# project code is written against <kicker/...> includes: the source tree is
# exposed under that prefix through a link in the build tree, and installed
# under include/kicker/ with the same layout
set(KICKER_INCLUDE_ROOT ${CMAKE_BINARY_DIR}/include)
file(MAKE_DIRECTORY ${KICKER_INCLUDE_ROOT})
file(CREATE_LINK ${CMAKE_SOURCE_DIR} ${KICKER_INCLUDE_ROOT}/kicker SYMBOLIC)

# -Wno-restrict: GCC 12 false positive in std::string (GCC bug 105329)
set(KICKER_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  list(APPEND KICKER_WARNINGS -Wno-restrict)
endif()
if(KICKER_WERROR)
  list(APPEND KICKER_WARNINGS -Werror)
endif()

# kicker_library(name EXPORT export_name SOURCES ... DEPS ...)
function(kicker_library name)
  cmake_parse_arguments(K "" "EXPORT" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(${name} STATIC ${K_SOURCES})
  add_library(kicker::${K_EXPORT} ALIAS ${name})
  set_target_properties(${name} PROPERTIES EXPORT_NAME ${K_EXPORT})
  target_include_directories(${name} PUBLIC
    $<BUILD_INTERFACE:${KICKER_INCLUDE_ROOT}>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_compile_options(${name} PRIVATE ${KICKER_WARNINGS})
  target_link_libraries(${name} PUBLIC ${K_PUBLIC_DEPS} PRIVATE ${K_PRIVATE_DEPS})
  install(TARGETS ${name} EXPORT kickerTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
endfunction()

# where the configs and assets are found at run time: the source tree in the
# build, share/kicker once installed (see env/world/paths.h)
set(KICKER_SOURCE_DATA_DIR ${CMAKE_SOURCE_DIR})
set(KICKER_INSTALL_DATA_DIR ${CMAKE_INSTALL_FULL_DATADIR}/kicker)

add_subdirectory(env)
add_subdirectory(agents)
add_subdirectory(hardware)

# kicker::env: everything a user of the environments links
add_library(kicker_env INTERFACE)
add_library(kicker::env ALIAS kicker_env)
set_target_properties(kicker_env PROPERTIES EXPORT_NAME env)
target_link_libraries(kicker_env INTERFACE kicker_world kicker_sim kicker_actions kicker_mdp kicker_games kicker_gym kicker_opponents)
install(TARGETS kicker_env EXPORT kickerTargets)

if(KICKER_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(KICKER_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
# the Python module (python/, cmake/kicker_python.cmake): ON when pybind11
# and Debian's interpreter with numpy are found
include(cmake/kicker_python.cmake)
if(KICKER_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()

# installation: headers under include/kicker/, data under share/kicker/,
# and a CMake package so that find_package(kicker CONFIG) works
install(DIRECTORY env/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/kicker/env FILES_MATCHING PATTERN "*.h")
install(DIRECTORY agents/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/kicker/agents FILES_MATCHING PATTERN "*.h")
install(DIRECTORY hardware/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/kicker/hardware FILES_MATCHING PATTERN "*.h")
install(DIRECTORY configs assets DESTINATION ${CMAKE_INSTALL_DATADIR}/kicker)
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/kickerConfig.cmake.in
  ${CMAKE_BINARY_DIR}/kickerConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/kicker)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/kickerConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(EXPORT kickerTargets NAMESPACE kicker:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/kicker)
install(FILES ${CMAKE_BINARY_DIR}/kickerConfig.cmake ${CMAKE_BINARY_DIR}/kickerConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/kicker)
