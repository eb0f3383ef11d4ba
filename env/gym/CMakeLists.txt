# env/gym: the Gymnasium-style environments.
kicker_library(kicker_gym EXPORT gym
  SOURCES rod_env.cc mdp_env.cc vector_env.cc ball_placement.cc
  PUBLIC_DEPS kicker_sim kicker_mdp kicker_opponents kicker_world Threads::Threads)
