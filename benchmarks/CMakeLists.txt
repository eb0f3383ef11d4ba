# Benchmarks (Google Benchmark). Executables only, not registered as tests:
#   build/benchmarks/bench_rod_env     (about 10 s; prints a summary at the end)
find_package(benchmark REQUIRED)

add_executable(bench_rod_env bench_rod_env.cc)
target_compile_options(bench_rod_env PRIVATE ${KICKER_WARNINGS})
target_link_libraries(bench_rod_env PRIVATE kicker::env mujoco::mujoco benchmark::benchmark)

#   build/benchmarks/bench_action_cycle (a few seconds; robot-side cycle vs physics)
add_executable(bench_action_cycle bench_action_cycle.cc)
target_compile_options(bench_action_cycle PRIVATE ${KICKER_WARNINGS})
target_link_libraries(bench_action_cycle PRIVATE kicker::env benchmark::benchmark)

#   build/benchmarks/bench_mdp_env (about 20 s; MdpEnv decisions/s and real-time factor, 1 thread vs vector env)
add_executable(bench_mdp_env bench_mdp_env.cc)
target_compile_options(bench_mdp_env PRIVATE ${KICKER_WARNINGS})
target_link_libraries(bench_mdp_env PRIVATE kicker::env)

#   build/benchmarks/bench_policy_iteration (a few seconds; thesis Table 7.2 beside this machine)
add_executable(bench_policy_iteration bench_policy_iteration.cc)
target_compile_options(bench_policy_iteration PRIVATE ${KICKER_WARNINGS})
target_link_libraries(bench_policy_iteration PRIVATE kicker_adp benchmark::benchmark)

#   build/benchmarks/bench_can (a few seconds; drive master cycle cost and CAN bus load per 20 ms cycle)
if(TARGET kicker_drives)
  add_executable(bench_can bench_can.cc)
  target_compile_options(bench_can PRIVATE ${KICKER_WARNINGS})
  target_link_libraries(bench_can PRIVATE kicker_drives benchmark::benchmark)
endif()

#   build/benchmarks/bench_detection (a few seconds; ball detection per 384x288 frame, beside rendering it)
if(TARGET kicker_camera)
  add_executable(bench_detection bench_detection.cc)
  target_compile_options(bench_detection PRIVATE ${KICKER_WARNINGS})
  target_link_libraries(bench_detection PRIVATE kicker_camera kicker_sim benchmark::benchmark)
endif()

#   build/benchmarks/bench_runner_latency (about 40 s; frame available → RPDOs + SYNC sent in one runner cycle, by part;
#   the loop's work with three console clients beside it without)
if(TARGET kicker_runner AND TARGET kicker_sim AND TARGET kicker_console)
  add_executable(bench_runner_latency bench_runner_latency.cc)
  target_compile_options(bench_runner_latency PRIVATE ${KICKER_WARNINGS})
  target_link_libraries(bench_runner_latency PRIVATE kicker_console kicker_runner kicker_sim PkgConfig::CPP_HTTPLIB)
endif()

#   build/benchmarks/bench_planning_tree (about a minute; the planning tree's playouts/s, nodes and latency for depths 1-3)
if(TARGET kicker_planning)
  add_executable(bench_planning_tree bench_planning_tree.cc)
  target_compile_options(bench_planning_tree PRIVATE ${KICKER_WARNINGS})
  target_link_libraries(bench_planning_tree PRIVATE kicker_planning)
endif()

#   build/benchmarks/bench_round_schedule (about 15 s; kicker train's rounds replayed under ways of placing decisions on K ranks)
add_executable(bench_round_schedule bench_round_schedule.cc)
target_compile_options(bench_round_schedule PRIVATE ${KICKER_WARNINGS})
target_link_libraries(bench_round_schedule PRIVATE kicker_training)

#   mpirun -n 4 --oversubscribe build/benchmarks/bench_scaling (about a minute; kicker train's rounds over 1, 2, 4 MPI ranks)
if(TARGET kicker_training_mpi)
  add_executable(bench_scaling bench_scaling.cc)
  target_compile_options(bench_scaling PRIVATE ${KICKER_WARNINGS})
  target_link_libraries(bench_scaling PRIVATE kicker_training_mpi)
endif()
