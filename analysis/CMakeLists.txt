add_library(o4a_analysis
  src/alignment.cc
  src/alpha_persistence.cc
  src/dependencies.cc
  src/embedding_quality.cc
  src/graph_audit.cc
  src/model_audit.cc
  src/isomap.cc
  src/neighbor_graph.cc
  src/pca.cc
  src/stress_refinement.cc
  src/topology_check.cc
)
target_include_directories(o4a_analysis PUBLIC include)
target_link_libraries(o4a_analysis
  PUBLIC o4a_core
  PRIVATE Ceres::ceres CGAL::CGAL CGAL::Eigen3_support nanoflann::nanoflann o4a_spectra o4a_gudhi Threads::Threads)
o4a_set_warnings(o4a_analysis)
