# hardware/runner: the hardware runner: HardwareBody, the
# SafetySupervisor, the 50 Hz loop and its log. Links the world model, the
# Player and the agents, never env/sim (DESIGN.md).
file(GLOB KICKER_RUNNER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
kicker_library(kicker_runner EXPORT runner
  SOURCES ${KICKER_RUNNER_SOURCES}
  PUBLIC_DEPS kicker_adp kicker_mdp kicker_actions kicker_camera kicker_drives kicker_can kicker_world)
