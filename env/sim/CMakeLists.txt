# env/sim: the MuJoCo table (model generation, drives, sensors, rendering).
kicker_library(kicker_sim EXPORT sim
  SOURCES mjcf_writer.cc sim_config.cc motor_model.cc step_schedule.cc live_step.cc contact_pair.cc near_pairs.cc ball_world.cc free_axes.cc sim_table.cc renderer.cc image_io.cc
  PUBLIC_DEPS kicker_world
  PRIVATE_DEPS mujoco::mujoco ${OSMESA_LIBRARY} opencv_core opencv_imgproc opencv_imgcodecs opencv_videoio)
target_include_directories(kicker_sim SYSTEM PRIVATE ${OSMESA_INCLUDE_DIR})
