# Runs one libFuzzer target for a bounded time, from the inputs it found before (CORPUS, which it
# adds to) and its seeds (SEEDS, read only). Fails on a crash, a sanitizer finding, a leak, a
# timeout or running out of memory, naming the input that caused it: libFuzzer writes it into
# ARTIFACTS. Fix the bug, then copy the input into tests/fuzz/regressions/TARGET/.
#
#   cmake -DFUZZER=... -DCORPUS=... -DARTIFACTS=... -DSECONDS=60 -DSEEDS=a;b -DOPTIONS=x;y -P
file(MAKE_DIRECTORY ${CORPUS} ${ARTIFACTS})
file(GLOB artifacts_before ${ARTIFACTS}/*)
foreach(seed IN LISTS SEEDS)
  if(NOT IS_DIRECTORY ${seed})
    message(FATAL_ERROR "seed folder ${seed} does not exist")
  endif()
endforeach()
execute_process(
  COMMAND ${FUZZER} -max_total_time=${SECONDS} -print_final_stats=1 -artifact_prefix=${ARTIFACTS}/
          ${OPTIONS} ${CORPUS} ${SEEDS}
  OUTPUT_VARIABLE output ERROR_VARIABLE output RESULT_VARIABLE status)
file(GLOB artifacts_after ${ARTIFACTS}/*)
if(artifacts_before)
  list(REMOVE_ITEM artifacts_after ${artifacts_before})
endif()
if(NOT status EQUAL 0)
  string(REPLACE ";" "\n  " found "${artifacts_after}")
  message(FATAL_ERROR "${output}\n${FUZZER} failed (${status}); the input that caused it:\n"
                      "  ${found}\nReplay it with: ${FUZZER} INPUT")
endif()
# On success only the numbers: CTest keeps the first kilobyte of a passing test's output.
string(REGEX MATCH "stat::number_of_executed_units: *([0-9]+)" executed "${output}")
set(executed ${CMAKE_MATCH_1})
string(REGEX MATCH "stat::average_exec_per_sec: *([0-9]+)" per_second "${output}")
set(per_second ${CMAKE_MATCH_1})
string(REGEX MATCH "DONE +(cov: [0-9]+ ft: [0-9]+ corp: [0-9]+/[0-9]+[a-zA-Z]*)" coverage "${output}")
set(coverage ${CMAKE_MATCH_1})
file(GLOB corpus ${CORPUS}/*)
list(LENGTH corpus corpus_size)
message(STATUS "fuzzed ${executed} inputs in ${SECONDS} s (${per_second}/s) without a finding; "
               "${coverage}; ${corpus_size} inputs kept in ${CORPUS}")
