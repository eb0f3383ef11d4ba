# GoogleTest suite, mirroring the source folders: one executable per
# *_test.cc, one CTest label per folder. Files named *_slow_test.cc are
# statistical or long runs and get the label `slow` instead (excluded by
# default: scripts/test runs `ctest -LE slow`; run them with `ctest -L slow`).
find_package(GTest REQUIRED)
include(GoogleTest)

foreach(folder world sim actions mdp games gym opponents)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*_test.cc)
  foreach(src ${sources})
    get_filename_component(name ${src} NAME_WE)
    set(target ${folder}_${name})
    add_executable(${target} ${src})
    target_compile_options(${target} PRIVATE ${KICKER_WARNINGS})
    target_link_libraries(${target} PRIVATE kicker_gym kicker_games kicker_opponents kicker_mdp kicker_actions kicker_sim kicker_world GTest::gtest_main)
    target_compile_definitions(${target} PRIVATE KICKER_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
    # one label per test: the folder, or `slow` for the long statistical
    # runs (a list would not survive gtest_discover_tests' PROPERTIES)
    set(label ${folder})
    if(name MATCHES "_slow_test$")
      set(label slow)
    endif()
    gtest_discover_tests(${target} PROPERTIES LABELS ${label} DISCOVERY_TIMEOUT 60)
  endforeach()
endforeach()

add_subdirectory(install)
