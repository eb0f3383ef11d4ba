# one direction of dependency: world → actions → mdp → opponents → games/gym;
# sim (MuJoCo) depends on world only
add_subdirectory(world)
add_subdirectory(sim)
add_subdirectory(actions)
add_subdirectory(mdp)
add_subdirectory(opponents)
add_subdirectory(games)
add_subdirectory(gym)
