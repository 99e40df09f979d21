find_package(GTest REQUIRED)
include(GoogleTest)

# o4a_add_test(<name> SOURCES … LIBS …): one GoogleTest binary per module folder.
function(o4a_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE O4A_SOURCE_DIR="${O4A_SOURCE_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "O4A_TEST_TMP=${CMAKE_BINARY_DIR}/test_tmp")
endfunction()

o4a_add_test(o4a_core_tests
  SOURCES core/config_test.cc core/rng_test.cc core/grid_topology_test.cc
          core/collision_checker_test.cc core/dataset_test.cc core/one4all_import_test.cc
          core/connectivity_graph_test.cc core/point_table_test.cc core/environment_slice_test.cc
          core/temp_files_test.cc core/file_hash_test.cc core/hdf5_file_test.cc
          test_util.cc
  LIBS o4a_core o4a_hdf5 o4a_opencv nlohmann_json::nlohmann_json)

o4a_add_test(o4a_sim_tests
  SOURCES sim/map_loader_test.cc sim/renderer_test.cc sim/simulator_test.cc sim/geodesic_test.cc
          sim/explorer_test.cc sim/episode_sampler_test.cc sim/random_floor_plan_test.cc sim/noise_test.cc
          sim/sim_test_util.cc test_util.cc
  LIBS o4a_sim o4a_core o4a_opencv)

# One smoke test per heavy library, so a broken install shows up by name.
o4a_add_test(o4a_smoke_tests
  SOURCES smoke/ceres_smoke_test.cc smoke/cgal_smoke_test.cc smoke/nlopt_smoke_test.cc
          smoke/opencv_smoke_test.cc smoke/eigen_smoke_test.cc
  LIBS Ceres::ceres CGAL::CGAL NLopt::nlopt_cxx o4a_opencv Eigen3::Eigen)
o4a_add_test(o4a_torch_smoke_test
  SOURCES smoke/torch_smoke_test.cc
  LIBS o4a_torch o4a_learn Ceres::ceres)

# The tree is laid out as .clang-format says.
add_test(NAME clang_format COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/format/check_format.sh ${O4A_SOURCE_DIR})

# Fuzzing: each reader's libFuzzer target, built by clang 14 in BUILD-fuzz/ and run on 2,000
# inputs from a fixed seed (O4A_FUZZ_SHORT_RUNS); tests/fuzz/run_fuzz.sh. The long run is
# `./run bench fuzz`.
option(O4A_TEST_FUZZ "Build the fuzz targets with clang and run each briefly as a test" ON)
if(O4A_TEST_FUZZ AND NOT O4A_SANITIZE)
  set(_fuzz_script ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/run_fuzz.sh)
  set(_fuzz_build ${CMAKE_BINARY_DIR}-fuzz)
  add_test(NAME fuzz_build COMMAND bash ${_fuzz_script} build ${O4A_SOURCE_DIR} ${_fuzz_build})
  set_tests_properties(fuzz_build PROPERTIES FIXTURES_SETUP fuzz_targets TIMEOUT 1200)
  execute_process(COMMAND bash ${_fuzz_script} targets OUTPUT_VARIABLE _fuzz_targets OUTPUT_STRIP_TRAILING_WHITESPACE)
  separate_arguments(_fuzz_targets)
  foreach(target IN LISTS _fuzz_targets)
    add_test(NAME ${target} COMMAND bash ${_fuzz_script} run ${_fuzz_build} ${target})
    set_tests_properties(${target} PROPERTIES FIXTURES_REQUIRED fuzz_targets TIMEOUT 300)
  endforeach()
endif()

# End-to-end: the CLI on tiny inputs, and h5py reading what we write.
add_test(NAME cli_end_to_end
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/apps/cli_test.sh $<TARGET_FILE:o4a> ${CMAKE_BINARY_DIR}/test_tmp/cli)
set_tests_properties(cli_end_to_end PROPERTIES TIMEOUT 600)
add_test(NAME demo_quick
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/apps/demo_test.sh $<TARGET_FILE:o4a> ${CMAKE_BINARY_DIR}/test_tmp/demo)
set_tests_properties(demo_quick PROPERTIES TIMEOUT 600)
# Bad input exits with its documented code and one line naming the file and the field;
# SIGINT/SIGTERM leave no .partial file and a rerun (or --resume) gives the same bytes.
add_test(NAME cli_exit_codes
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/apps/exit_codes_test.sh $<TARGET_FILE:o4a> ${CMAKE_BINARY_DIR}/test_tmp/exit_codes)
set_tests_properties(cli_exit_codes PROPERTIES TIMEOUT 300)
add_test(NAME cli_interrupt
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/apps/interrupt_test.sh $<TARGET_FILE:o4a> ${CMAKE_BINARY_DIR}/test_tmp/interrupt)
set_tests_properties(cli_interrupt PROPERTIES TIMEOUT 600)
add_test(NAME generalisation_sweep
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/apps/sweep_test.sh ${CMAKE_BINARY_DIR} ${CMAKE_BINARY_DIR}/test_tmp/sweep)
set_tests_properties(generalisation_sweep PROPERTIES TIMEOUT 600)

o4a_add_test(o4a_learn_tests
  SOURCES learn/learn_test.cc learn/motion_consensus_test.cc test_util.cc
  LIBS o4a_learn o4a_sim o4a_core)

# learn/src's torch internals, tested on tensors directly.
o4a_add_test(o4a_learn_torch_tests
  SOURCES learn/augmentation_test.cc
  LIBS o4a_torch o4a_learn o4a_core)

o4a_add_test(o4a_analysis_tests
  SOURCES analysis/embedding_test.cc analysis/topology_test.cc analysis/graph_audit_test.cc
          analysis/peer_crosscheck_test.cc analysis/model_audit_test.cc test_util.cc
  LIBS o4a_analysis o4a_core nlohmann_json::nlohmann_json)

o4a_add_test(o4a_viz_tests
  SOURCES viz/navigation_report_test.cc viz/audit_report_test.cc viz/topology_report_test.cc
  LIBS o4a_viz o4a_core)

# The navigator links without o4a_sim (the deployment API needs no simulator).
o4a_add_test(o4a_navigator_tests
  SOURCES navigator/navigator_test.cc navigator/evaluation_setup_test.cc test_util.cc
  LIBS o4a_navigator o4a_core)
# The oracle baseline in the simulator, on the built-in maps.
o4a_add_test(o4a_navigator_sim_tests
  SOURCES navigator/oracle_on_maps_test.cc
  LIBS o4a_navigator o4a_sim o4a_core)

# The notebooks: every command block runs, in order, on the tiny config, and every figure shown exists.
add_test(NAME notebooks
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/notebooks/run_notebooks.py ${O4A_SOURCE_DIR} ${CMAKE_BINARY_DIR}
          ${CMAKE_BINARY_DIR}/test_tmp/notebooks)
set_tests_properties(notebooks PROPERTIES TIMEOUT 900)

# ROS 1 (when ros/ was built): the nodes' logic without a master, and the whole loop through
# a rosmaster on a free port (a tiny bundle trained in the test).
if(O4A_WITH_ROS)
  o4a_add_test(o4a_ros_tests SOURCES ros/ros_logic_test.cc LIBS o4a_ros o4a_core)
  add_test(NAME ros_loop
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/ros/ros_loop_test.sh $<TARGET_FILE:o4a> $<TARGET_FILE_DIR:o4a_sim_node>
            ${CMAKE_BINARY_DIR}/test_tmp/ros_loop)
  set_tests_properties(ros_loop PROPERTIES TIMEOUT 170)
  if(TARGET o4a_ros_bag)
    add_test(NAME ros_rosbag_import
      COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/ros/rosbag_import_test.sh $<TARGET_FILE:o4a>
              $<TARGET_FILE_DIR:o4a_sim_node> ${CMAKE_BINARY_DIR}/test_tmp/ros_rosbag_import)
    set_tests_properties(ros_rosbag_import PROPERTIES TIMEOUT 170)
  endif()
endif()
