# libFuzzer targets, one per file reader (configured with -DO4A_FUZZ=ON; tests/fuzz/run_fuzz.sh
# builds and runs them), and the program that writes their seed corpora.
add_library(o4a_fuzz_support STATIC fuzz_support.cc h5_input.cc valid_files.cc)
target_include_directories(o4a_fuzz_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(o4a_fuzz_support PUBLIC O4A_SOURCE_DIR="${O4A_SOURCE_DIR}")
target_link_libraries(o4a_fuzz_support PUBLIC o4a_core PRIVATE o4a_hdf5)
o4a_set_warnings(o4a_fuzz_support)

function(o4a_add_fuzzer name)
  add_executable(${name} ${name}.cc)
  target_link_libraries(${name} PRIVATE o4a_fuzz_support ${ARGN})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  o4a_set_warnings(${name})
endfunction()

o4a_add_fuzzer(map_yaml_fuzz o4a_sim)
o4a_add_fuzzer(dataset_fuzz)
o4a_add_fuzzer(embeddings_fuzz)
o4a_add_fuzzer(graph_h5_fuzz)
o4a_add_fuzzer(graphml_fuzz)
o4a_add_fuzzer(point_table_fuzz)
o4a_add_fuzzer(config_fuzz o4a_sim o4a_learn_options)
o4a_add_fuzzer(bundle_fuzz o4a_sim o4a_learn_options)
o4a_add_fuzzer(one4all_import_fuzz)

add_executable(o4a_fuzz_seeds make_seeds.cc)
target_link_libraries(o4a_fuzz_seeds PRIVATE o4a_fuzz_support o4a_sim o4a_learn_options o4a_opencv)
o4a_set_warnings(o4a_fuzz_seeds)
