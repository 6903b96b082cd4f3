# apfield::fuzz_coverage: what the libraries that read untrusted input (scenario files, PNG files)
# add to be fuzzed. With APFIELD_BUILD_FUZZERS they report coverage and comparisons to libFuzzer
# (-fsanitize=fuzzer-no-link); executables that link them without libFuzzer, such as the tests,
# get the sanitizer runtime's empty hooks. The simulation and drawing layers are left out: the
# fuzzers reach them little, and their instrumentation would slow the test suite.
option(APFIELD_BUILD_FUZZERS
       "Build the libFuzzer targets in tests/fuzz/ and their timed tests (Clang, with sanitizers)" OFF)
add_library(apfield_fuzz_coverage INTERFACE)
add_library(apfield::fuzz_coverage ALIAS apfield_fuzz_coverage)
if(APFIELD_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "APFIELD_BUILD_FUZZERS needs Clang's libFuzzer (Debian: clang-14 and "
                        "libclang-rt-14-dev); the sanitize preset selects clang++-14")
  endif()
  target_compile_options(apfield_fuzz_coverage INTERFACE -fsanitize=fuzzer-no-link)
endif()
