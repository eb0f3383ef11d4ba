# hardware/camera: the robot's camera under the table: frame sources (V4L2
# device, video file, image sequence), the stall watchdog, ball detection and
# the camera-to-table calibration. No MuJoCo: the simulator's frame source
# (sim_frame_source.h) is header-only and used by whoever links kicker_sim.
file(GLOB KICKER_CAMERA_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
kicker_library(kicker_camera EXPORT camera
  SOURCES ${KICKER_CAMERA_SOURCES}
  PUBLIC_DEPS kicker_world opencv_core opencv_imgproc opencv_imgcodecs opencv_videoio opencv_calib3d Threads::Threads)
