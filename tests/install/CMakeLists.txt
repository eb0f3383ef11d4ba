# Install test: install this build into a prefix inside the build tree, then
# configure, build and run a separate project that uses it through
# find_package(kicker CONFIG REQUIRED) and kicker::env (consumer/), all by
# run_install_test.cmake; a failing step says which one and why.
#
# The test installs what has been built: run ctest after building the project
# (cmake --build build; ctest --test-dir build). There is deliberately no
# fixture that builds from inside ctest: a second build of the same tree
# races with any build already running in it. If something installable is
# missing, step 1 fails and says so.
#
# Run alone with: ctest --test-dir build -L install --output-on-failure
set(KICKER_INSTALL_TEST_DIR ${CMAKE_CURRENT_BINARY_DIR})

add_test(NAME install_consumer
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${CMAKE_BINARY_DIR}
    -DPREFIX=${KICKER_INSTALL_TEST_DIR}/prefix
    -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/consumer
    -DCONSUMER_BUILD=${KICKER_INSTALL_TEST_DIR}/consumer-build
    -DCONFIG=$<CONFIG>
    "-DGENERATOR=${CMAKE_GENERATOR}"
    -DMAKE_PROGRAM=${CMAKE_MAKE_PROGRAM}
    -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/run_install_test.cmake)
set_tests_properties(install_consumer PROPERTIES
  LABELS install
  TIMEOUT 600)
