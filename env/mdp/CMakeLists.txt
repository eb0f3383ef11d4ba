# env/mdp: the MDP of thesis chapter 5 (states, actions, modules), the state
# classifier, and later the Player. No MuJoCo.
file(GLOB KICKER_MDP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
kicker_library(kicker_mdp EXPORT mdp
  SOURCES ${KICKER_MDP_SOURCES}
  PUBLIC_DEPS kicker_actions kicker_world)
