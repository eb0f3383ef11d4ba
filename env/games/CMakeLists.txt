# env/games: the action games of thesis §6.2.2 played on the simulated table,
# and the figures that show their outcomes (OpenCV drawing).
file(GLOB KICKER_GAMES_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
kicker_library(kicker_games EXPORT games
  SOURCES ${KICKER_GAMES_SOURCES}
  PUBLIC_DEPS kicker_sim kicker_actions kicker_world
  PRIVATE_DEPS opencv_core opencv_imgproc opencv_imgcodecs)
