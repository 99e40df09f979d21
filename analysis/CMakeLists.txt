add_library(o4a_analysis
  src/dependencies.cc
)
target_include_directories(o4a_analysis PUBLIC include)
target_link_libraries(o4a_analysis
  PUBLIC o4a_core
  PRIVATE Ceres::ceres CGAL::CGAL CGAL::Eigen3_support nanoflann::nanoflann o4a_spectra o4a_gudhi)
o4a_set_warnings(o4a_analysis)
