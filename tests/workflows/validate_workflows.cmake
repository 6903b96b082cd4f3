# Fails when a GitHub Actions file of the repository breaks GitHub's schema, so that a mistake in
# .github/ shows in the suite rather than as a workflow GitHub refuses to start. It first checks
# that the validator rejects each file of broken/ with the error that file's first line expects
# (a validator that passed everything would prove nothing), then validates every
# .github/workflows/*.yml and every .github/actions/*/action.yml. Run as:
#   cmake [-DNODE=<node>] -DVALIDATOR=<cli.mjs> -DSOURCE_DIR=<repository>
#         -P validate_workflows.cmake
cmake_minimum_required(VERSION 3.25)

if(NOT NODE)
  find_program(NODE node)
endif()
if(NOT NODE)
  message(FATAL_ERROR "node not found; scripts/setup --workflows installs Debian's nodejs")
endif()

# The validator takes a file ending in action.yml or action.yaml as an action, others as workflows.
function(validate file out_status out_report)
  execute_process(COMMAND "${NODE}" "${VALIDATOR}" "${file}"
                  RESULT_VARIABLE status OUTPUT_VARIABLE report ERROR_VARIABLE report)
  set(${out_status} "${status}" PARENT_SCOPE)
  set(${out_report} "${report}" PARENT_SCOPE)
endfunction()

set(problems "")
file(GLOB_RECURSE broken "${SOURCE_DIR}/tests/workflows/broken/*.yml")
list(SORT broken)
foreach(file IN LISTS broken)
  file(STRINGS "${file}" first_line LIMIT_COUNT 1)
  if(NOT first_line MATCHES "^# expect: (.+)$")
    string(APPEND problems "  ${file}: its first line must be '# expect: ERROR TEXT'\n")
    continue()
  endif()
  set(expected "${CMAKE_MATCH_1}")
  validate("${file}" status report)
  string(FIND "${report}" "${expected}" at)
  if(status EQUAL 0)
    string(APPEND problems "  ${file}: accepted, but it is broken (${expected})\n")
  elseif(at EQUAL -1)
    string(APPEND problems
           "  ${file}: rejected (exit ${status}) without '${expected}':\n${report}\n")
  endif()
endforeach()
list(LENGTH broken broken_count)
if(broken_count EQUAL 0)
  string(APPEND problems "  no broken fixture in tests/workflows/broken/\n")
endif()

file(GLOB workflows "${SOURCE_DIR}/.github/workflows/*.yml"
                    "${SOURCE_DIR}/.github/workflows/*.yaml")
file(GLOB actions "${SOURCE_DIR}/.github/actions/*/action.yml"
                  "${SOURCE_DIR}/.github/actions/*/action.yaml")
set(files ${workflows} ${actions})
list(SORT files)
if(NOT workflows)
  string(APPEND problems "  no workflow in ${SOURCE_DIR}/.github/workflows\n")
endif()
foreach(file IN LISTS files)
  validate("${file}" status report)
  if(status EQUAL 0)
    message(STATUS "valid: ${file}")
  else()
    string(APPEND problems "  ${file} (exit ${status}):\n${report}\n")
  endif()
endforeach()

if(problems)
  message(FATAL_ERROR "GitHub Actions files:\n${problems}")
endif()
list(LENGTH files count)
message(STATUS "${count} GitHub Actions files valid; ${broken_count} broken ones rejected")
