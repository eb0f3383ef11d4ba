# The console's page in a real browser: node's test runner drives Debian's
# chromium through playwright-core (which downloads no browser). npm ci
# installs the driver from package-lock.json first (a fixture of its own).
find_program(KICKER_NODE node)
find_program(KICKER_NPM npm)
if(KICKER_NODE AND KICKER_NPM)
  add_test(NAME console_npm_ci
           COMMAND ${KICKER_NPM} ci --no-audit --no-fund --prefer-offline
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(console_npm_ci PROPERTIES LABELS console FIXTURES_SETUP console_npm TIMEOUT 300)
  add_test(NAME console_browser
           COMMAND ${CMAKE_COMMAND} -E env KICKER_BIN=$<TARGET_FILE:kicker> KICKER_ROOT=${CMAKE_SOURCE_DIR}
                   ${KICKER_NODE} --test --test-concurrency=1 console.test.mjs
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  # alone: the console's server threads run at SCHED_IDLE (configs/console.json),
  # so beside other tests on every core the page would be starved of updates
  set_tests_properties(console_browser PROPERTIES LABELS console FIXTURES_REQUIRED console_npm TIMEOUT 900
                       RUN_SERIAL TRUE)
else()
  # no silent skip: the test is there and says what is missing
  add_test(NAME console_browser
           COMMAND sh -c "echo 'tests/console needs node and npm (scripts/setup installs nodejs and npm)' >&2; exit 1")
  set_tests_properties(console_browser PROPERTIES LABELS console)
endif()
