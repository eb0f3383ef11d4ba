# hardware/can: CAN frames, the CanTransport interface, SocketCAN, and the
# user-space transports (in-process bus with a fault plan, UDP framing).
file(GLOB KICKER_CAN_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
kicker_library(kicker_can EXPORT can
  SOURCES ${KICKER_CAN_SOURCES}
  PUBLIC_DEPS kicker_world Threads::Threads)
