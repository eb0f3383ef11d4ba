# GoogleTest suite, mirroring the source folders: one executable per
# *_test.cc, one CTest label per folder. Files named *_slow_test.cc are
# statistical or long runs and get the label `slow` instead (excluded by
# default: scripts/test runs `ctest -LE slow`; run them with `ctest -L slow`).
find_package(GTest REQUIRED)
include(GoogleTest)

# kicker_add_tests(folder label LIBS lib...): one test executable per
# ${folder}/*_test.cc, labelled `label` (or `slow`)
function(kicker_add_tests folder label)
  cmake_parse_arguments(K "" "" "LIBS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*_test.cc)
  string(REPLACE "/" "_" prefix ${folder})
  foreach(src ${sources})
    get_filename_component(name ${src} NAME_WE)
    set(target ${prefix}_${name})
    add_executable(${target} ${src})
    target_compile_options(${target} PRIVATE ${KICKER_WARNINGS})
    target_link_libraries(${target} PRIVATE ${K_LIBS} GTest::gtest_main)
    target_compile_definitions(${target} PRIVATE KICKER_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
    # one label per test: the folder, or `slow` for the long statistical
    # runs (a list would not survive gtest_discover_tests' PROPERTIES)
    set(test_label ${label})
    if(name MATCHES "_slow_test$")
      set(test_label slow)
    endif()
    gtest_discover_tests(${target} PROPERTIES LABELS ${test_label} DISCOVERY_TIMEOUT 60)
  endforeach()
endfunction()

set(KICKER_ENV_LIBS kicker_gym kicker_games kicker_opponents kicker_mdp kicker_actions kicker_sim kicker_world)
foreach(folder world sim actions mdp games gym opponents)
  kicker_add_tests(${folder} ${folder} LIBS ${KICKER_ENV_LIBS})
endforeach()

# agents/ and hardware/: each subfolder's tests link its library (added by
# the subfolder's own CMakeLists when it exists)
foreach(folder adp baselines training)
  if(TARGET kicker_${folder})
    kicker_add_tests(agents/${folder} agents LIBS kicker_${folder} ${KICKER_ENV_LIBS})
  endif()
endforeach()
foreach(folder can drives camera runner)
  if(TARGET kicker_${folder})
    kicker_add_tests(hardware/${folder} hardware LIBS kicker_${folder} ${KICKER_ENV_LIBS})
  endif()
endforeach()

add_subdirectory(install)
