# agents/calibration: `kicker fit` — the simulator fitted to a table's own
# recordings (Ceres for the trajectory least squares), the overlay it writes
# and the draws of `kicker train --randomize`. Not installed: it links Ceres,
# which users of the installed environments need not have.
find_package(Ceres REQUIRED)
file(GLOB KICKER_CALIBRATION_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(kicker_calibration STATIC ${KICKER_CALIBRATION_SOURCES})
target_include_directories(kicker_calibration PUBLIC $<BUILD_INTERFACE:${KICKER_INCLUDE_ROOT}>)
target_compile_options(kicker_calibration PRIVATE ${KICKER_WARNINGS})
target_link_libraries(kicker_calibration PUBLIC kicker_runner kicker_sim kicker_world PRIVATE Ceres::ceres)
