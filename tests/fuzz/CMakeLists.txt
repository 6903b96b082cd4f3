# Fuzz targets: each an LLVMFuzzerTestOneInput over one reader of untrusted input. With
# APFIELD_BUILD_FUZZERS (Clang; the sanitize preset) each is a libFuzzer program and fuzz.TARGET
# fuzzes it for APFIELD_FUZZ_SECONDS from its seeds; otherwise replay_main.cpp drives it. Either
# way fuzz.TARGET.regressions replays regressions/TARGET/: inputs that once found a bug (or, until
# one does, a seed, so that the test replays something).
set(APFIELD_FUZZ_SECONDS 60 CACHE STRING "Seconds each fuzz.TARGET test fuzzes for")
set(APFIELD_FUZZ_ARTIFACTS "${PROJECT_BINARY_DIR}/fuzz-artifacts" CACHE PATH
    "Where the fuzz tests leave the inputs that made a fuzzer fail")

# apfield_add_fuzzer(NAME SOURCES file... LIBRARIES lib... [FUZZ_SOURCES file...]
#                    SEEDS folder... LIMITS libFuzzer-flag... OPTIONS libFuzzer-flag...):
# NAME_fuzzer and its tests. LIMITS (time and memory an input may take) apply to the regression
# inputs too; OPTIONS only to fuzzing.
function(apfield_add_fuzzer name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "SOURCES;LIBRARIES;FUZZ_SOURCES;SEEDS;LIMITS;OPTIONS")
  set(target ${name}_fuzzer)
  add_executable(${target} ${arg_SOURCES})
  target_link_libraries(${target} PRIVATE ${arg_LIBRARIES} apfield::warnings apfield::determinism)
  file(GLOB regressions CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name}/*)
  if(NOT regressions)
    message(FATAL_ERROR "tests/fuzz/regressions/${name}/ is empty; keep an input there, so that "
                        "fuzz.${name}.regressions can fail")
  endif()
  if(NOT APFIELD_BUILD_FUZZERS)
    target_sources(${target} PRIVATE replay_main.cpp)
    add_test(NAME fuzz.${name}.regressions COMMAND ${target} ${regressions})
    return()
  endif()
  target_sources(${target} PRIVATE ${arg_FUZZ_SOURCES})
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  add_test(NAME fuzz.${name}.regressions COMMAND ${target} ${arg_LIMITS} ${regressions})
  add_test(NAME fuzz.${name}
           COMMAND ${CMAKE_COMMAND} -DFUZZER=$<TARGET_FILE:${target}>
                   -DCORPUS=${CMAKE_CURRENT_BINARY_DIR}/corpus/${name}
                   -DARTIFACTS=${APFIELD_FUZZ_ARTIFACTS}/${name} -DSECONDS=${APFIELD_FUZZ_SECONDS}
                   "-DSEEDS=${arg_SEEDS}" "-DOPTIONS=${arg_LIMITS};${arg_OPTIONS}"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.cmake)
  math(EXPR timeout "${APFIELD_FUZZ_SECONDS} + 120")
  # The fuzzers open no GL driver, so LeakSanitizer can stay on for them: a leak is a finding.
  set_tests_properties(fuzz.${name} fuzz.${name}.regressions PROPERTIES
    TIMEOUT ${timeout} ENVIRONMENT "ASAN_OPTIONS=detect_leaks=1")
endfunction()

# An input that runs longer than -timeout (s), or makes the process larger than -rss_limit_mb or
# allocate more than -malloc_limit_mb at once, is a finding: a file that stalls apfield or makes it
# reserve gigabytes is a bug like a crash. A scenario's largest honest allocation is a sweep's
# 100,000 runs; an image's, a few rows.
apfield_add_fuzzer(scenario_reader
  SOURCES scenario_reader_fuzzer.cpp
  LIBRARIES apfield::io
  SEEDS ${PROJECT_SOURCE_DIR}/figures ${CMAKE_CURRENT_SOURCE_DIR}/seeds/scenario_reader
  LIMITS -timeout=20 -rss_limit_mb=2048 -malloc_limit_mb=512
  OPTIONS -max_len=8192 -dict=${CMAKE_CURRENT_SOURCE_DIR}/scenario.dict)
target_include_directories(scenario_reader_fuzzer PRIVATE ${PROJECT_SOURCE_DIR}/src/io)
# Scenario inputs name their maps relative to the working directory: tests/fuzz, for maps/.
set_tests_properties(fuzz.scenario_reader.regressions PROPERTIES
  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
if(APFIELD_BUILD_FUZZERS)
  set_tests_properties(fuzz.scenario_reader PROPERTIES WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
endif()

# The occupancy maps' PGM reader: its largest honest allocation is one row, 32 MB of 16-bit
# samples at the cell limit.
apfield_add_fuzzer(pgm_reader
  SOURCES pgm_reader_fuzzer.cpp
  LIBRARIES apfield::io
  SEEDS ${CMAKE_CURRENT_SOURCE_DIR}/seeds/pgm_reader ${PROJECT_SOURCE_DIR}/figures/maps
  LIMITS -timeout=20 -rss_limit_mb=2048 -malloc_limit_mb=64
  OPTIONS -max_len=65536 -dict=${CMAKE_CURRENT_SOURCE_DIR}/pgm.dict)
target_include_directories(pgm_reader_fuzzer PRIVATE ${PROJECT_SOURCE_DIR}/src/io)

set(png_seeds ${CMAKE_CURRENT_BINARY_DIR}/seeds/png_reader)
apfield_add_fuzzer(png_reader
  SOURCES png_reader_fuzzer.cpp
  FUZZ_SOURCES png_crc_mutator.cpp
  LIBRARIES apfield::compare apfield::png apfield::zlib
  SEEDS ${png_seeds} ${CMAKE_CURRENT_SOURCE_DIR}/../snapshots
  LIMITS -timeout=20 -rss_limit_mb=2048 -malloc_limit_mb=64
  OPTIONS -max_len=65536 -dict=${CMAKE_CURRENT_SOURCE_DIR}/png.dict)
target_include_directories(png_reader_fuzzer PRIVATE ${PROJECT_SOURCE_DIR}/src/compare)

if(APFIELD_BUILD_FUZZERS)
  # The hand-made PNG seeds are written at build time, beside the snapshot goldens' real figures.
  add_executable(png_seeds png_seeds.cpp)
  target_compile_features(png_seeds PRIVATE cxx_std_20)
  target_link_libraries(png_seeds PRIVATE apfield::png apfield::warnings)
  add_custom_command(OUTPUT ${png_seeds}.written
                     COMMAND png_seeds ${png_seeds}
                     COMMAND ${CMAKE_COMMAND} -E touch ${png_seeds}.written
                     DEPENDS png_seeds
                     COMMENT "Writing the PNG fuzzer's seeds into ${png_seeds}"
                     VERBATIM)
  add_custom_target(png_fuzz_seeds ALL DEPENDS ${png_seeds}.written)
endif()
