# env/actions: the atomic action controllers of thesis chapter 3. No MuJoCo:
# they read the WorldModel and write RodCommands.
file(GLOB KICKER_ACTIONS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
kicker_library(kicker_actions EXPORT actions
  SOURCES ${KICKER_ACTIONS_SOURCES}
  PUBLIC_DEPS kicker_world)
