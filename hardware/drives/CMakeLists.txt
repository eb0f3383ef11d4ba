# hardware/drives: the CANopen CiA 301/402 drive master for the robot's eight
# axes (4 rods x slide + turn), its codecs, and FakeCia402Drive, a drive
# emulator that runs on any CanTransport (tests, the virtual table).
file(GLOB KICKER_DRIVES_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
kicker_library(kicker_drives EXPORT drives
  SOURCES ${KICKER_DRIVES_SOURCES}
  PUBLIC_DEPS kicker_can kicker_world)
