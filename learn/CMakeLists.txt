# The bundle's metadata and the options read from configs need no torch: the fuzz build (O4A_FUZZ)
# takes this library alone.
add_library(o4a_learn_options
  src/bundle.cc
  src/options.cc
)
target_include_directories(o4a_learn_options PUBLIC include)
target_link_libraries(o4a_learn_options PUBLIC o4a_core PRIVATE yaml-cpp)
o4a_set_warnings(o4a_learn_options)
if(O4A_FUZZ)
  return()
endif()

# Torch stays inside learn/src: public headers are torch-free (pimpl), so only these
# translation units pay torch's compile time.
add_library(o4a_learn
  src/augmentation.cc
  src/backbone.cc
  src/chains.cc
  src/closure_verification.cc
  src/dead_reckoning.cc
  src/dead_reckoning_agreement.cc
  src/forward_kinematics.cc
  src/frame_store.cc
  src/geodesic_regressor.cc
  src/graph_builder.cc
  src/heading_labels.cc
  src/inverse_kinematics.cc
  src/local_batch.cc
  src/local_objective.cc
  src/local_validation.cc
  src/losses.cc
  src/mined_revisits.cc
  src/mlp.cc
  src/models.cc
  src/motion_consensus.cc
  src/placement_refinement.cc
  src/latent_neighbours.cc
  src/registration.cc
  src/revisits.cc
  src/torch_runtime.cc
  src/train_heads.cc
  src/train_ik.cc
  src/train_local.cc
  src/training_log.cc
  src/training_loop.cc
)
target_include_directories(o4a_learn PUBLIC include)
target_link_libraries(o4a_learn PUBLIC o4a_core o4a_learn_options PRIVATE o4a_torch yaml-cpp nanoflann::nanoflann Eigen3::Eigen Ceres::ceres)
o4a_set_warnings(o4a_learn)
