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
  RESULT_VARIABLE status)
file(GLOB artifacts_after ${ARTIFACTS}/*)
if(artifacts_before)
  list(REMOVE_ITEM artifacts_after ${artifacts_before})
endif()
if(NOT status EQUAL 0)
  string(REPLACE ";" "\n  " found "${artifacts_after}")
  message(FATAL_ERROR "${FUZZER} failed (${status}); the input that caused it:\n  ${found}\n"
                      "Replay it with: ${FUZZER} INPUT")
endif()
file(GLOB corpus ${CORPUS}/*)
list(LENGTH corpus corpus_size)
message(STATUS "fuzzed for ${SECONDS} s without a finding; the corpus holds ${corpus_size} inputs")
