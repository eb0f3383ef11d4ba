# env/world: geometry, configuration, Observation, RodCommand. No MuJoCo.
kicker_library(kicker_world EXPORT world
  SOURCES json_config.cc config_overlay.cc table_config.cc geometry.cc paths.cc atomic_file.cc
    ball_filter.cc world_model.cc
  PUBLIC_DEPS nlohmann_json::nlohmann_json Eigen3::Eigen)
target_compile_definitions(kicker_world PRIVATE
  KICKER_SOURCE_DATA_DIR="${KICKER_SOURCE_DATA_DIR}"
  KICKER_INSTALL_DATA_DIR="${KICKER_INSTALL_DATA_DIR}")
