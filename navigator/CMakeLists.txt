add_library(o4a_navigator
  src/baselines.cc
  src/calibration.cc
  src/dependencies.cc
  src/evaluation.cc
  src/evaluation_setup.cc
  src/goal_coverage.cc
  src/graph_attractor.cc
  src/lattice_search.cc
  src/methods.cc
  src/metrics.cc
  src/models_latent.cc
  src/navigator.cc
  src/potential.cc
)
target_include_directories(o4a_navigator PUBLIC include)
target_link_libraries(o4a_navigator PUBLIC o4a_core o4a_learn PRIVATE NLopt::nlopt_cxx Eigen3::Eigen Threads::Threads)
o4a_set_warnings(o4a_navigator)
