# hardware/: the real table. One library per subfolder (DESIGN.md):
# can (frames, transports), drives (CiA 402 master), camera (frame sources,
# ball detection, calibration), runner (the 50 Hz loop, safety supervisor,
# logs) and virtual_table (the simulated table as the runner's world).
foreach(sub can drives camera runner virtual_table)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${sub}/CMakeLists.txt)
    add_subdirectory(${sub})
  endif()
endforeach()
