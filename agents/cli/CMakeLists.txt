# the `kicker` command line
add_library(kicker_cli_lib STATIC cli_args.cc progress.cc cmd_mjcf.cc cmd_sim.cc cmd_render.cc cmd_mdp.cc cmd_game.cc cmd_play.cc)
target_compile_options(kicker_cli_lib PRIVATE ${KICKER_WARNINGS})
target_link_libraries(kicker_cli_lib PUBLIC kicker_world kicker_sim kicker_actions kicker_mdp kicker_games kicker_gym kicker_opponents)
add_executable(kicker kicker_main.cc)
target_compile_options(kicker PRIVATE ${KICKER_WARNINGS})
target_link_libraries(kicker PRIVATE kicker_cli_lib)
install(TARGETS kicker RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
