# env/opponents: scripted players for the opponent's rods. No MuJoCo.
kicker_library(kicker_opponents EXPORT opponents
  SOURCES tracker.cc
  PUBLIC_DEPS kicker_world)
