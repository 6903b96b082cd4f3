# Checks scripts/ci-summary on three CI runs made of fixture files: one where everything passed;
# one with failed tests, snapshots failing in each way check_snapshot.cmake records (drawing,
# simulation, both, no render, no simulation), a suite that did not run, a JUnit file cut short
# and a failed figure set; and one whose build failed. Each summary must equal
# expected-CASE.md line for line. Run as:
#   cmake -DSUMMARY=<scripts/ci-summary> -DFIXTURES=<tests/ci_summary> -DWORK=<folder>
#         -P check_ci_summary.cmake
cmake_minimum_required(VERSION 3.25)

set(problems "")

# Runs the summary over WORK/CASE with ARGN and compares it with expected-CASE.md.
function(check_case case)
  execute_process(COMMAND "${SUMMARY}" "${WORK}/${case}" ${ARGN}
                  RESULT_VARIABLE status ERROR_VARIABLE errors)
  if(NOT status EQUAL 0)
    string(APPEND problems "  ${case}: ci-summary exited ${status}: ${errors}\n")
  else()
    file(READ "${WORK}/${case}/summary.md" actual)
    file(READ "${FIXTURES}/expected-${case}.md" expected)
    if(NOT actual STREQUAL expected)
      string(APPEND problems
             "  ${case}: the summary differs from expected-${case}.md:\n${actual}\n")
    endif()
  endif()
  set(problems "${problems}" PARENT_SCOPE)
endfunction()

file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
file(COPY "${FIXTURES}/passing" "${FIXTURES}/failing" DESTINATION "${WORK}")

# The passing run's figure set: three files of 1,000, 500 and 20,000 bytes.
string(REPEAT "x" 500 bytes500)
string(REPEAT "${bytes500}" 2 bytes1000)
string(REPEAT "${bytes1000}" 20 bytes20000)
file(WRITE "${WORK}/passing/figures/index.html" "${bytes1000}")
file(WRITE "${WORK}/passing/figures/manifest.json" "${bytes500}")
file(WRITE "${WORK}/passing/figures/fig05_unicycle_trajectory.png" "${bytes20000}")
check_case(passing --tests-exit 0 --figures-exit 0 --figures-seconds 28.31)

# A snapshot test whose simulation failed leaves an empty folder, which git does not keep.
file(MAKE_DIRECTORY "${WORK}/failing/snapshots/basin_beta20_unicycle")
check_case(failing --tests-exit 8 --figures-exit 1 --figures-seconds 3.4)

# A run whose configure or build failed: no JUnit file, no snapshot, no apfield to render with.
file(MAKE_DIRECTORY "${WORK}/not-built")
check_case(not-built --tests-exit 2)

execute_process(COMMAND "${SUMMARY}" "${WORK}/no-such-folder" RESULT_VARIABLE status
                ERROR_VARIABLE errors)
if(NOT status EQUAL 2 OR NOT errors MATCHES "no-such-folder: not a folder")
  string(APPEND problems "  a missing folder: exit ${status} (expected 2), '${errors}'\n")
endif()

if(problems)
  message(FATAL_ERROR "scripts/ci-summary:\n${problems}")
endif()
