# env/opponents: scripted players for the opponent's rods (SPEC §7). No
# MuJoCo: they read the mirrored view through a WorldModel and play the
# atomic actions of env/actions.
file(GLOB KICKER_OPPONENTS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
kicker_library(kicker_opponents EXPORT opponents
  SOURCES ${KICKER_OPPONENTS_SOURCES}
  PUBLIC_DEPS kicker_actions kicker_world)
