# Benchmarks (Google Benchmark). Executables only, not registered as tests:
#   build/benchmarks/bench_rod_env     (about 10 s; prints a summary at the end)
find_package(benchmark REQUIRED)

add_executable(bench_rod_env bench_rod_env.cc)
target_compile_options(bench_rod_env PRIVATE ${KICKER_WARNINGS})
target_link_libraries(bench_rod_env PRIVATE kicker::env mujoco::mujoco benchmark::benchmark)
