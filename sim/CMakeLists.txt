add_library(o4a_sim
  src/actuation_noise.cc
  src/coverage_grid.cc
  src/episode_sampler.cc
  src/explorer.cc
  src/geodesic.cc
  src/laser_scanner.cc
  src/map_loader.cc
  src/moved_furniture.cc
  src/occupancy_map.cc
  src/pose_cover.cc
  src/random_floor_plan.cc
  src/renderer.cc
  src/simulator.cc
)
target_include_directories(o4a_sim PUBLIC include)
target_link_libraries(o4a_sim PUBLIC o4a_core PRIVATE o4a_opencv yaml-cpp Threads::Threads)
o4a_set_warnings(o4a_sim)
