# agents/: action selection and learning (DESIGN.md): adp (the ADP agent),
# baselines (KiRo's decision tree), training (pretraining and evaluation in
# simulation), planning (the planning tree), calibration (`kicker fit`),
# console (the operator's web page, docs/console.md), cli (the `kicker`
# command line).
foreach(sub adp baselines planning training calibration console)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${sub}/CMakeLists.txt)
    add_subdirectory(${sub})
  endif()
endforeach()
add_subdirectory(cli)
