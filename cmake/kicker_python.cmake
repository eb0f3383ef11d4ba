# The Python module (python/): built when pybind11 and Debian's interpreter
# with numpy are found. The interpreter is pinned to /usr/bin/python3 (the
# Debian one that python3-numpy, python3-dev and python3-pytest belong to);
# pass -DPython3_EXECUTABLE=... to choose another, and -DKICKER_BUILD_PYTHON=OFF
# to skip the module. An interpreter without numpy or headers is reported,
# never used silently; with -DKICKER_BUILD_PYTHON=ON it is an error.
set(KICKER_BUILD_PYTHON AUTO CACHE STRING "Build the Python module: AUTO (when found), ON, OFF")
set_property(CACHE KICKER_BUILD_PYTHON PROPERTY STRINGS AUTO ON OFF)

set(kicker_python_why "")
if(KICKER_BUILD_PYTHON STREQUAL "OFF")
  set(kicker_python_why "KICKER_BUILD_PYTHON=OFF")
elseif(KICKER_BUILD_PYTHON STREQUAL "AUTO" AND ("${CMAKE_CXX_FLAGS} ${CMAKE_EXE_LINKER_FLAGS}" MATCHES "-fsanitize"
        OR (DEFINED KICKER_SANITIZE AND NOT KICKER_SANITIZE STREQUAL "" AND NOT KICKER_SANITIZE STREQUAL "OFF")))
  # a sanitized module cannot be imported into an unsanitized interpreter
  set(kicker_python_why "a sanitized build (-fsanitize, KICKER_SANITIZE): the module would need the sanitizer runtime preloaded")
else()
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "the Python interpreter the module is built for (Debian's)")
  endif()
  find_package(Python3 COMPONENTS Interpreter Development.Module NumPy)
  if(NOT Python3_Interpreter_FOUND)
    set(kicker_python_why "no Python interpreter at '${Python3_EXECUTABLE}'")
  elseif(NOT Python3_Development.Module_FOUND)
    set(kicker_python_why "no Python headers for ${Python3_EXECUTABLE} (Debian: python3-dev)")
  elseif(NOT Python3_NumPy_FOUND)
    set(kicker_python_why "${Python3_EXECUTABLE} has no numpy (Debian: python3-numpy, for /usr/bin/python3)")
  else()
    find_package(pybind11 2.6 CONFIG QUIET)
    if(NOT pybind11_FOUND)
      set(kicker_python_why "pybind11 not found (Debian: pybind11-dev)")
    endif()
  endif()
endif()

if(kicker_python_why STREQUAL "")
  message(STATUS "Python module: ON, for ${Python3_EXECUTABLE} (Python ${Python3_VERSION}, numpy ${Python3_NumPy_VERSION})")
  add_subdirectory(python)
elseif(KICKER_BUILD_PYTHON STREQUAL "ON")
  message(FATAL_ERROR "Python module requested (KICKER_BUILD_PYTHON=ON) but: ${kicker_python_why}")
elseif(KICKER_BUILD_PYTHON STREQUAL "OFF")
  message(STATUS "Python module: OFF (${kicker_python_why})")
else()
  message(WARNING "Python module: not built: ${kicker_python_why}. "
                  "Use Debian's interpreter: -DPython3_EXECUTABLE=/usr/bin/python3 (scripts/setup installs "
                  "pybind11-dev python3-dev python3-numpy python3-pytest).")
endif()
