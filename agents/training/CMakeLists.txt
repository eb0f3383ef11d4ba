# agents/training: pretraining and evaluation in simulation — the ADP agent
# (or a baseline) playing MdpEnv against the scripted opponents — and the
# fidelity check of the simulated table (action games, ball height, Table 7.3).
file(GLOB KICKER_TRAINING_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
kicker_library(kicker_training EXPORT training
  SOURCES ${KICKER_TRAINING_SOURCES}
  PUBLIC_DEPS kicker_adp kicker_baselines kicker_games kicker_gym kicker_opponents)
