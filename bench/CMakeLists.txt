find_package(benchmark REQUIRED)

add_executable(o4a_sim_bench sim_bench.cc)
target_link_libraries(o4a_sim_bench PRIVATE o4a_sim o4a_core benchmark::benchmark)
target_compile_definitions(o4a_sim_bench PRIVATE O4A_SOURCE_DIR="${O4A_SOURCE_DIR}")
