# libFuzzer targets, one per input boundary: one executable per
# fuzz/<name>_fuzzer.cc, its seed corpus in fuzz/corpus/<name>/ and every
# input that once crashed or hung it in fuzz/regressions/<name>/. Built with
# -DKICKER_BUILD_FUZZERS=ON (clang) in the sanitized tree build-asan/;
# scripts/fuzz [NAME] [--seconds S] runs them. The corpus and the
# regressions are also a CTest test per fuzzer (label `fuzz`): each input
# run once, so that scripts/test --sanitize replays them.
set(KICKER_FUZZ_LIBS)
foreach(lib kicker_console kicker_virtual_table kicker_runner kicker_camera kicker_drives kicker_can
            kicker_training kicker_baselines kicker_adp
            kicker_gym kicker_games kicker_opponents kicker_mdp kicker_actions kicker_sim kicker_world)
  if(TARGET ${lib})
    list(APPEND KICKER_FUZZ_LIBS ${lib})
  endif()
endforeach()

file(GLOB fuzzers CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_fuzzer.cc)
foreach(src ${fuzzers})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_compile_options(${name} PRIVATE ${KICKER_WARNINGS})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(${name} PRIVATE ${KICKER_FUZZ_LIBS})
  target_compile_definitions(${name} PRIVATE KICKER_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  string(REGEX REPLACE "_fuzzer$" "" short ${name})
  set(inputs ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${short})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${short})
    list(APPEND inputs ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${short})
  endif()
  add_test(NAME fuzz_${short} COMMAND ${name} -runs=0 ${inputs})
  set_tests_properties(fuzz_${short} PROPERTIES LABELS fuzz TIMEOUT 300)
endforeach()
