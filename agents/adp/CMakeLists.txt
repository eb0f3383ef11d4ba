# agents/adp: the ADP agent — transition counts, normalization with the
# exploration function and the opponent models' weighting, policy
# iteration, the Selector, and the table files (thesis §4.2, §5.3, §6.3).
file(GLOB KICKER_ADP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
kicker_library(kicker_adp EXPORT adp
  SOURCES ${KICKER_ADP_SOURCES}
  PUBLIC_DEPS kicker_mdp kicker_world)
