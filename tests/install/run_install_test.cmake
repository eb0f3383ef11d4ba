# run_install_test.cmake: the install_consumer test (see CMakeLists.txt).
#   cmake -DBUILD_DIR=<kicker build> -DPREFIX=<install prefix>
#         -DSOURCE=<consumer source> [-DCONSUMER_BUILD=<dir>] [-DCONFIG=Release]
#         [-DGENERATOR=...] [-DMAKE_PROGRAM=...] [-DCXX_COMPILER=...]
#         -P run_install_test.cmake
# Steps: 1 install, 2 configure the consumer, 3 build it, 4 run it. The
# prefix and the consumer's build are wiped first, so every run starts clean.
cmake_minimum_required(VERSION 3.22)

foreach(var BUILD_DIR PREFIX SOURCE)
  if(NOT DEFINED ${var} OR "${${var}}" STREQUAL "")
    message(FATAL_ERROR "install_consumer: -D${var}=... is required")
  endif()
endforeach()
if(NOT DEFINED CONSUMER_BUILD OR CONSUMER_BUILD STREQUAL "")
  set(CONSUMER_BUILD ${PREFIX}-consumer-build)
endif()
if(NOT DEFINED CONFIG OR CONFIG STREQUAL "")
  set(CONFIG Release)
endif()

# run a step; on failure stop with the step's name, command and output
function(run_step step)
  cmake_parse_arguments(S "" "WORKING_DIRECTORY;OUTPUT" "COMMAND" ${ARGN})
  if(NOT S_WORKING_DIRECTORY)
    set(S_WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  endif()
  string(REPLACE ";" " " shown "${S_COMMAND}")
  message(STATUS "install_consumer: ${step}\n   ${shown}")
  execute_process(COMMAND ${S_COMMAND}
    WORKING_DIRECTORY ${S_WORKING_DIRECTORY}
    RESULT_VARIABLE rc
    OUTPUT_VARIABLE out
    ERROR_VARIABLE out)
  if(NOT rc STREQUAL "0")
    message(FATAL_ERROR "install_consumer: FAILED at step ${step} (exit ${rc})\n"
      "command: ${shown}\n"
      "output:\n${out}")
  endif()
  if(S_OUTPUT)
    set(${S_OUTPUT} "${out}" PARENT_SCOPE)
  endif()
endfunction()

file(REMOVE_RECURSE ${PREFIX} ${CONSUMER_BUILD})
file(MAKE_DIRECTORY ${CONSUMER_BUILD})

# 1: install
if(NOT EXISTS ${BUILD_DIR}/cmake_install.cmake)
  message(FATAL_ERROR "install_consumer: FAILED at step 1/4 (install): ${BUILD_DIR} is not a configured build tree")
endif()
run_step("1/4 (install; the project must have been built first: cmake --build ${BUILD_DIR})"
  COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${PREFIX} --config ${CONFIG})
foreach(f include/kicker/env/gym/rod_env.h share/kicker/configs/rod_env.json share/kicker/assets/table.xml)
  if(NOT EXISTS ${PREFIX}/${f})
    message(FATAL_ERROR "install_consumer: FAILED at step 1/4 (install): ${PREFIX}/${f} was not installed")
  endif()
endforeach()
file(GLOB_RECURSE config_files ${PREFIX}/*/kickerConfig.cmake)
if(NOT config_files)
  message(FATAL_ERROR "install_consumer: FAILED at step 1/4 (install): no kickerConfig.cmake under ${PREFIX}")
endif()

# 2: configure the consumer against the prefix only (no package registry, so
# neither the build tree nor an older install can stand in for it)
set(configure_args -S ${SOURCE} -B ${CONSUMER_BUILD}
  -DCMAKE_PREFIX_PATH=${PREFIX}
  -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF
  -DCMAKE_BUILD_TYPE=${CONFIG})
if(GENERATOR)
  list(APPEND configure_args -G ${GENERATOR})
endif()
if(MAKE_PROGRAM)
  list(APPEND configure_args -DCMAKE_MAKE_PROGRAM=${MAKE_PROGRAM})
endif()
if(CXX_COMPILER)
  list(APPEND configure_args -DCMAKE_CXX_COMPILER=${CXX_COMPILER})
endif()
run_step("2/4 (configure the consumer: find_package(kicker CONFIG REQUIRED))"
  COMMAND ${CMAKE_COMMAND} ${configure_args})
file(STRINGS ${CONSUMER_BUILD}/CMakeCache.txt kicker_dir_line REGEX "^kicker_DIR:")
string(REGEX REPLACE "^kicker_DIR:[A-Z]+=" "" kicker_dir "${kicker_dir_line}")
file(REAL_PATH ${PREFIX} real_prefix)
if(EXISTS "${kicker_dir}")
  file(REAL_PATH ${kicker_dir} kicker_dir)
endif()
string(FIND "${kicker_dir}" "${real_prefix}/" at)
if(NOT at EQUAL 0)
  message(FATAL_ERROR "install_consumer: FAILED at step 2/4 (configure): kicker was found at '${kicker_dir}', "
    "not in the prefix ${PREFIX}")
endif()

# 3: build it
run_step("3/4 (build the consumer)"
  COMMAND ${CMAKE_COMMAND} --build ${CONSUMER_BUILD} --config ${CONFIG})

# 4: run it, from a directory without configs/ so that only the installed data is used
set(exe ${CONSUMER_BUILD}/bin/kicker_consumer)
if(NOT EXISTS ${exe})
  message(FATAL_ERROR "install_consumer: FAILED at step 4/4 (run): ${exe} was not built")
endif()
run_step("4/4 (run the consumer)"
  COMMAND ${exe} ${PREFIX}/share/kicker/configs/rod_env.json
  WORKING_DIRECTORY ${CONSUMER_BUILD}
  OUTPUT out)
message(STATUS "install_consumer: consumer output:\n${out}")
if(NOT out MATCHES "(^|\n)OK")
  message(FATAL_ERROR "install_consumer: FAILED at step 4/4 (run): the consumer exited 0 but did not print OK")
endif()
message(STATUS "install_consumer: passed")
