add_library(o4a_core
  src/atomic_write.cc
  src/collision_checker.cc
  src/config.cc
  src/connectivity_graph.cc
  src/dataset.cc
  src/embeddings_file.cc
  src/environment_slice.cc
  src/errors.cc
  src/file_hash.cc
  src/graphml_reader.cc
  src/grid_topology.cc
  src/hdf5_file.cc
  src/hdf5_global_heap.cc
  src/one4all_import.cc
  src/point_table.cc
  src/pose.cc
  src/progress.cc
  src/rng.cc
  src/statistics.cc
  src/temp_files.cc
  src/text_file.cc
)
target_include_directories(o4a_core PUBLIC include)
target_link_libraries(o4a_core PUBLIC Eigen3::Eigen PRIVATE o4a_hdf5 o4a_opencv EXPAT::EXPAT OpenSSL::Crypto yaml-cpp nlohmann_json::nlohmann_json Threads::Threads)
o4a_set_warnings(o4a_core)
