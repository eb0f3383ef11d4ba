# the `kicker` command line
file(GLOB KICKER_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cc)
add_library(kicker_cli_lib STATIC cli_args.cc console_args.cc distributed.cc env_args.cc game_report.cc planner_args.cc progress.cc robot_args.cc robot_console.cc robot_games.cc run_report.cc runner_game.cc sweep_progress.cc ${KICKER_CLI_SOURCES})
target_compile_options(kicker_cli_lib PRIVATE ${KICKER_WARNINGS})
target_link_libraries(kicker_cli_lib PUBLIC kicker_calibration kicker_console kicker_virtual_table kicker_runner kicker_camera kicker_training kicker_planning kicker_baselines kicker_adp kicker_world kicker_sim kicker_actions kicker_mdp kicker_games kicker_gym kicker_opponents)
# mpirun -n K kicker train|eval: the rounds' envs and the games across ranks
if(TARGET kicker_training_mpi)
  target_link_libraries(kicker_cli_lib PUBLIC kicker_training_mpi)
endif()
add_executable(kicker kicker_main.cc)
target_compile_options(kicker PRIVATE ${KICKER_WARNINGS})
target_link_libraries(kicker PRIVATE kicker_cli_lib)
install(TARGETS kicker RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
