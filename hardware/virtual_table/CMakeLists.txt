# hardware/virtual_table: the simulated table as the hardware runner's world:
# eight emulated CiA 402 drives move the simulated rods, the
# under-table camera is rendered, a referee serves and counts goals. The one
# hardware part that links env/sim.
file(GLOB KICKER_VIRTUAL_TABLE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
kicker_library(kicker_virtual_table EXPORT virtual_table
  SOURCES ${KICKER_VIRTUAL_TABLE_SOURCES}
  PUBLIC_DEPS kicker_gym kicker_opponents kicker_sim kicker_camera kicker_drives kicker_can kicker_world)
