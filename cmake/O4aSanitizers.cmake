# AddressSanitizer + UndefinedBehaviorSanitizer for every target (O4A_SANITIZE, ./run sanitize; and the
# fuzz build, O4A_FUZZ). An undefined-behaviour report aborts, so a test or a fuzzer sees it as a failure.
if(O4A_SANITIZE OR O4A_FUZZ)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(O4A_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "O4A_FUZZ needs clang (libFuzzer): configure with CC=clang-14 CXX=clang++-14")
  endif()
  # Coverage instrumentation everywhere; the fuzz targets link libFuzzer's main themselves.
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
