# Optional instrumented builds (docs/robustness.md). Both are off by default.
#   ROUTEGRAPH_SANITIZE="address,undefined"  every target built with these sanitizers
#                                            (scripts/test.sh builds build-asan so).
#   ROUTEGRAPH_FUZZ=ON                       libFuzzer targets in fuzz/ (clang only); the
#                                            libraries get coverage instrumentation.
set(ROUTEGRAPH_SANITIZE "" CACHE STRING "Sanitizers for every target, e.g. address,undefined (empty: none)")
option(ROUTEGRAPH_FUZZ "Build the libFuzzer targets in fuzz/ (clang)" OFF)

if(ROUTEGRAPH_SANITIZE)
  add_compile_options(-fsanitize=${ROUTEGRAPH_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${ROUTEGRAPH_SANITIZE})
endif()
if(ROUTEGRAPH_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "ROUTEGRAPH_FUZZ needs clang (e.g. -DCMAKE_CXX_COMPILER=clang++-14)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
