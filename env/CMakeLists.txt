add_subdirectory(world)
add_subdirectory(sim)
add_subdirectory(gym)
add_subdirectory(opponents)
