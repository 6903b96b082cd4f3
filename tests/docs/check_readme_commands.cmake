# Fails when the README stops being a landing page a newcomer can act on: it must open with its
# title and exactly two commands, each `scripts/setup && cmake --workflow --preset NAME` for a
# workflow preset of CMakePresets.json; .ci/run must run the second word for word; and it must stay
# under 250 lines, the reference being in docs/. Run as:
#   cmake -DSOURCE_DIR=<repository> -P check_readme_commands.cmake
cmake_minimum_required(VERSION 3.25)
set(max_lines 250)

file(READ "${SOURCE_DIR}/README.md" text)
string(REGEX MATCHALL "\n" newlines "${text}")
list(LENGTH newlines line_count)
file(STRINGS "${SOURCE_DIR}/README.md" readme)
set(problems "")
if(line_count GREATER_EQUAL max_lines)
  string(APPEND problems "  README.md has ${line_count} lines; move reference text to docs/\n")
endif()

# The opening: title, empty line, fence, two commands, fence.
list(SUBLIST readme 0 6 opening)
list(GET opening 2 fence_open)
list(GET opening 5 fence_close)
if(NOT fence_open STREQUAL "```sh" OR NOT fence_close STREQUAL "```")
  string(APPEND problems "  README.md does not open with its title and a block of two commands\n")
endif()
list(SUBLIST opening 3 2 commands)

file(READ "${SOURCE_DIR}/CMakePresets.json" presets)
string(JSON workflow_count LENGTH "${presets}" workflowPresets)
math(EXPR last "${workflow_count} - 1")
set(workflows "")
foreach(index RANGE ${last})
  string(JSON name GET "${presets}" workflowPresets ${index} name)
  list(APPEND workflows "${name}")
endforeach()

foreach(command IN LISTS commands)
  if(command MATCHES "^scripts/setup && cmake --workflow --preset ([a-z]+)$")
    if(NOT CMAKE_MATCH_1 IN_LIST workflows)
      string(APPEND problems "  README.md: '${command}': no workflow preset '${CMAKE_MATCH_1}'\n")
    endif()
  else()
    string(APPEND problems "  README.md: '${command}' is not set-up then one workflow preset\n")
  endif()
endforeach()

list(GET commands 1 test_command)
file(READ "${SOURCE_DIR}/.ci/run" ci)
# Word for word, and not the start of a longer word (a preset "test2").
string(REGEX REPLACE "([][+.*()^$?|\\])" "\\\\\\1" pattern "${test_command}")
if(NOT ci MATCHES "(^|[^a-z0-9_-])${pattern}([^a-z0-9_-]|$)")
  string(APPEND problems "  .ci/run does not run the README's test command '${test_command}'\n")
endif()

if(problems)
  message(FATAL_ERROR "The README's opening commands:\n${problems}")
endif()
list(JOIN commands "', '" quoted)
message(STATUS "readme_commands: '${quoted}'; .ci/run runs the second; README ${line_count} lines")
