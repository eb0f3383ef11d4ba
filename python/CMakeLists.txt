# The Python module: kicker._kicker (pybind11) and the pure-Python package
# kicker/ around it (Gymnasium's API, spaces, config overrides), laid out in
# ${CMAKE_BINARY_DIR}/python/kicker so that
#   PYTHONPATH=build/python /usr/bin/python3 -c "import kicker"
# works from the build tree; installed under lib/python3.X/dist-packages/kicker
# (on the default prefix /usr/local, a directory on Debian's sys.path).
# Built for Debian's interpreter (/usr/bin/python3, with python3-numpy) by
# default: another python3 earlier in PATH is not picked up silently.

# --- the module itself
pybind11_add_module(_kicker MODULE
  src/module.cc src/envs.cc src/vector.cc src/adp.cc src/bench.cc src/video.cc)
target_compile_options(_kicker PRIVATE ${KICKER_WARNINGS})
target_include_directories(_kicker PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(_kicker PRIVATE kicker::env kicker_adp kicker_training)
set(KICKER_PYTHON_DIR ${CMAKE_BINARY_DIR}/python)
set_target_properties(_kicker PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${KICKER_PYTHON_DIR}/kicker)

# --- the pure-Python package, copied beside the module (re-copied on change)
file(GLOB KICKER_PY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/kicker/*.py)
set(KICKER_PY_OUTPUTS)
foreach(src ${KICKER_PY_SOURCES})
  get_filename_component(name ${src} NAME)
  add_custom_command(OUTPUT ${KICKER_PYTHON_DIR}/kicker/${name}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${src} ${KICKER_PYTHON_DIR}/kicker/${name}
    DEPENDS ${src} VERBATIM)
  list(APPEND KICKER_PY_OUTPUTS ${KICKER_PYTHON_DIR}/kicker/${name})
endforeach()
# where the package finds configs/ and assets/: the source tree from the
# build tree, share/kicker (relative to the package) once installed
set(KICKER_PY_DATA_DIR "${KICKER_SOURCE_DATA_DIR}")
configure_file(_data_dir.py.in ${KICKER_PYTHON_DIR}/kicker/_data_dir.py @ONLY)
set(KICKER_PYTHON_INSTALL_DIR lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages CACHE STRING
    "where cmake --install puts the kicker package (relative to the prefix)")
file(RELATIVE_PATH KICKER_PY_DATA_REL
  ${CMAKE_INSTALL_PREFIX}/${KICKER_PYTHON_INSTALL_DIR}/kicker ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_DATADIR}/kicker)
configure_file(_data_dir_installed.py.in ${CMAKE_CURRENT_BINARY_DIR}/installed/_data_dir.py @ONLY)
add_custom_target(kicker_python_package ALL DEPENDS ${KICKER_PY_OUTPUTS})
add_dependencies(_kicker kicker_python_package)

install(TARGETS _kicker LIBRARY DESTINATION ${KICKER_PYTHON_INSTALL_DIR}/kicker)
install(FILES ${KICKER_PY_SOURCES} ${CMAKE_CURRENT_BINARY_DIR}/installed/_data_dir.py
  DESTINATION ${KICKER_PYTHON_INSTALL_DIR}/kicker)

# --- the tests: pytest with Debian's interpreter, one CTest test (label python)
if(KICKER_BUILD_TESTS)
  add_test(NAME python_pytest
    COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests
    WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
  set_tests_properties(python_pytest PROPERTIES
    LABELS python
    TIMEOUT 900
    ENVIRONMENT "PYTHONPATH=${KICKER_PYTHON_DIR};PYTHONDONTWRITEBYTECODE=1;KICKER_BUILD_DIR=${CMAKE_BINARY_DIR};KICKER_PYTHON_INSTALL_DIR=${KICKER_PYTHON_INSTALL_DIR}")
endif()
