# agents/planning: Tacke's decision-theoretic planning tree (thesis §2.2,
# Fig. 2.8) as a Selector, its playouts on restored copies of the simulated
# table, the reaction hypotheses learned by counting, and the leaf heuristics.
file(GLOB KICKER_PLANNING_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
kicker_library(kicker_planning EXPORT planning
  SOURCES ${KICKER_PLANNING_SOURCES}
  PUBLIC_DEPS kicker_adp kicker_baselines kicker_gym kicker_opponents kicker_sim kicker_mdp kicker_world)
