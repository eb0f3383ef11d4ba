# agents/calibration: `kicker fit` — the simulator fitted to a table's own
# recordings (Ceres for the trajectory least squares, NLopt's derivative-free
# optimizers for the action-level fit to the games' rates), the overlay it
# writes and the draws of `kicker train --randomize`. Not installed: it links
# Ceres and NLopt, which users of the installed environments need not have.
find_package(Ceres REQUIRED)
find_package(NLopt REQUIRED)
file(GLOB KICKER_CALIBRATION_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(kicker_calibration STATIC ${KICKER_CALIBRATION_SOURCES})
target_include_directories(kicker_calibration PUBLIC $<BUILD_INTERFACE:${KICKER_INCLUDE_ROOT}>)
target_compile_options(kicker_calibration PRIVATE ${KICKER_WARNINGS})
target_link_libraries(kicker_calibration PUBLIC kicker_runner kicker_sim kicker_world kicker_games PRIVATE Ceres::ceres NLopt::nlopt)
