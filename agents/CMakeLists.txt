# agents/: action selection and learning (DESIGN.md): adp (the ADP agent),
# baselines (KiRo's decision tree), training (pretraining and evaluation in
# simulation), calibration (`kicker fit`), cli (the `kicker` command line).
foreach(sub adp baselines training calibration)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${sub}/CMakeLists.txt)
    add_subdirectory(${sub})
  endif()
endforeach()
add_subdirectory(cli)
