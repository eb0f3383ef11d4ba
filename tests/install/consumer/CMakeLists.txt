# A project outside the Kicker tree that uses an installed Kicker, as a user
# would: find_package(kicker CONFIG REQUIRED) and the kicker::env target.
# Built and run by tests/install/run_install_test.cmake.
cmake_minimum_required(VERSION 3.22)
project(kicker_consumer LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

find_package(kicker CONFIG REQUIRED)
message(STATUS "kicker ${kicker_VERSION} from ${kicker_DIR}")

add_executable(kicker_consumer main.cc)
# the installed headers must compile cleanly in a user's project too
target_compile_options(kicker_consumer PRIVATE -Wall -Wextra -Wpedantic -Werror)
target_link_libraries(kicker_consumer PRIVATE kicker::env)
# bin/ with every generator (the genex stops multi-config subfolders)
set_target_properties(kicker_consumer PROPERTIES RUNTIME_OUTPUT_DIRECTORY $<1:${CMAKE_BINARY_DIR}/bin>)
