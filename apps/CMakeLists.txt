add_executable(o4a
  main.cc
  analysis_figures.cc
  app_context.cc
  cmd_audit.cc
  cmd_audit_model.cc
  cmd_collect.cc
  cmd_demo.cc
  demo_figures.cc
  cmd_graph.cc
  cmd_import.cc
  cmd_import_rosbag.cc
  cmd_maps.cc
  cmd_navigate.cc
  navigation_robustness.cc
  cmd_points.cc
  cmd_render.cc
  cmd_topology.cc
  cmd_train.cc
  cmd_version.cc
  report_files.cc
)
target_link_libraries(o4a PRIVATE o4a_core o4a_sim o4a_learn o4a_navigator o4a_analysis o4a_viz CLI11::CLI11 nlohmann_json::nlohmann_json
  o4a_opencv yaml-cpp)  # main.cc catches their exceptions
target_compile_definitions(o4a PRIVATE O4A_SOURCE_DIR="${O4A_SOURCE_DIR}" O4A_VERSION="${PROJECT_VERSION}")
# The CLI lands at build/o4a.
set_target_properties(o4a PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
o4a_set_warnings(o4a)
if(TARGET o4a_ros_bag)
  target_link_libraries(o4a PRIVATE o4a_ros_bag)
  target_compile_definitions(o4a PRIVATE O4A_WITH_ROSBAG)
endif()
