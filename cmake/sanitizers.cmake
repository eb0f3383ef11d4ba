# Sanitizers and fuzzing instrumentation for every target of the build.
#
#   KICKER_SANITIZE=address,undefined  compiles and links everything with
#     these sanitizers, halting on the first report (-fno-sanitize-recover);
#     scripts/test --sanitize builds build-asan/ this way with clang.
#   KICKER_BUILD_FUZZERS=ON  adds libFuzzer's coverage instrumentation to
#     every library (-fsanitize=fuzzer-no-link) and builds the fuzz targets
#     of fuzz/ (clang only), so one sanitized tree holds tests and fuzzers.
set(KICKER_SANITIZE "" CACHE STRING "Sanitizers for every target, e.g. address,undefined")
option(KICKER_BUILD_FUZZERS "Build the libFuzzer targets of fuzz/ (clang)" OFF)

if(KICKER_SANITIZE)
  add_compile_options(-fsanitize=${KICKER_SANITIZE} -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${KICKER_SANITIZE})
endif()
if(KICKER_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "KICKER_BUILD_FUZZERS needs clang (libFuzzer); configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
