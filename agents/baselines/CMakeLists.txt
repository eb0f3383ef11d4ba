# agents/baselines: selectors to compare the ADP agent with (thesis §2.2).
file(GLOB KICKER_BASELINES_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
kicker_library(kicker_baselines EXPORT baselines
  SOURCES ${KICKER_BASELINES_SOURCES}
  PUBLIC_DEPS kicker_mdp)
