# the `kicker` command line
add_library(kicker_cli_lib STATIC cli_args.cc cmd_mjcf.cc)
target_compile_options(kicker_cli_lib PRIVATE ${KICKER_WARNINGS})
target_link_libraries(kicker_cli_lib PUBLIC kicker_world kicker_sim)
add_executable(kicker kicker_main.cc)
target_compile_options(kicker PRIVATE ${KICKER_WARNINGS})
target_link_libraries(kicker PRIVATE kicker_cli_lib)
install(TARGETS kicker RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
