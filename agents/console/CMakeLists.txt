# agents/console: the operator console (docs/console.md): an HTTP server
# (cpp-httplib, Debian's libcpp-httplib-dev) with the page embedded, the
# snapshot the loop publishes without waiting, and the control queue.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CPP_HTTPLIB REQUIRED IMPORTED_TARGET GLOBAL cpp-httplib)
file(GLOB KICKER_CONSOLE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
file(GLOB KICKER_CONSOLE_WEB CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/web/*)
set(KICKER_CONSOLE_ASSETS ${CMAKE_CURRENT_BINARY_DIR}/console_assets.cc)
add_custom_command(OUTPUT ${KICKER_CONSOLE_ASSETS}
  COMMAND ${CMAKE_COMMAND} -DWEB=${CMAKE_CURRENT_SOURCE_DIR}/web -DOUT=${KICKER_CONSOLE_ASSETS}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_assets.cmake
  DEPENDS ${KICKER_CONSOLE_WEB} ${CMAKE_CURRENT_SOURCE_DIR}/embed_assets.cmake
  COMMENT "embedding the console's page")
# a front end like the command line: not part of the installed package
add_library(kicker_console STATIC ${KICKER_CONSOLE_SOURCES} ${KICKER_CONSOLE_ASSETS})
target_include_directories(kicker_console PUBLIC ${KICKER_INCLUDE_ROOT})
target_compile_options(kicker_console PRIVATE ${KICKER_WARNINGS})
target_link_libraries(kicker_console PUBLIC kicker_runner kicker_games kicker_sim kicker_adp kicker_mdp kicker_opponents kicker_world
  PRIVATE PkgConfig::CPP_HTTPLIB)
