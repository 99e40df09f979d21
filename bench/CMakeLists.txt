find_package(benchmark REQUIRED)

add_executable(o4a_sim_bench sim_bench.cc)
target_link_libraries(o4a_sim_bench PRIVATE o4a_sim o4a_core benchmark::benchmark)
target_compile_definitions(o4a_sim_bench PRIVATE O4A_SOURCE_DIR="${O4A_SOURCE_DIR}")

add_executable(o4a_heads_bench heads_bench.cc)
target_link_libraries(o4a_heads_bench PRIVATE o4a_learn o4a_sim o4a_core benchmark::benchmark)
target_compile_definitions(o4a_heads_bench PRIVATE O4A_SOURCE_DIR="${O4A_SOURCE_DIR}")

add_executable(o4a_make_floorplan make_floorplan.cc)
target_link_libraries(o4a_make_floorplan PRIVATE o4a_core)
target_include_directories(o4a_make_floorplan PRIVATE ${O4A_SOURCE_DIR}/tests/analysis)

add_executable(o4a_navigator_bench navigator_bench.cc)
target_link_libraries(o4a_navigator_bench PRIVATE o4a_navigator o4a_learn o4a_sim o4a_core benchmark::benchmark)
target_compile_definitions(o4a_navigator_bench PRIVATE O4A_SOURCE_DIR="${O4A_SOURCE_DIR}")


# One training step of each stage by phase, and the CPU's peak (torch: only this program pays for it).
add_executable(o4a_training_step_bench training_step_bench.cc)
target_link_libraries(o4a_training_step_bench PRIVATE o4a_learn o4a_sim o4a_core o4a_torch benchmark::benchmark)
target_compile_definitions(o4a_training_step_bench PRIVATE O4A_SOURCE_DIR="${O4A_SOURCE_DIR}")
