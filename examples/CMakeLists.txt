# Programs that use the libraries the way a user would (notebooks_md/deploy_navigator.md).
add_executable(o4a_robot_loop robot_loop.cc)
target_link_libraries(o4a_robot_loop PRIVATE o4a_navigator o4a_learn o4a_sim o4a_core)
target_compile_definitions(o4a_robot_loop PRIVATE O4A_SOURCE_DIR="${O4A_SOURCE_DIR}")
