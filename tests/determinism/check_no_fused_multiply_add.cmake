# Fails when an object of the core holds an x86-64 fused multiply-add, which rounds a * b + c once
# where simulate() rounds twice: -ffp-contract=off promises none, and Clang's fast-math broke that
# promise in the batch kernel until src/CMakeLists.txt turned approximate functions off. Run as:
# cmake -DOBJDUMP=<objdump> -DOBJECTS=<object>|<object>|... -P check_no_fused_multiply_add.cmake
cmake_minimum_required(VERSION 3.25)
string(REPLACE "|" ";" objects "${OBJECTS}")
set(problems "")
foreach(object IN LISTS objects)
  execute_process(COMMAND "${OBJDUMP}" -d --no-show-raw-insn "${object}"
                  OUTPUT_VARIABLE listing RESULT_VARIABLE status)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "${OBJDUMP} could not disassemble ${object}")
  endif()
  string(REGEX MATCHALL "[ \t]vfn?m(add|sub)[0-9a-z]*" fused "${listing}")
  list(LENGTH fused count)
  if(count GREATER 0)
    list(GET fused 0 first)
    string(STRIP "${first}" first)
    string(APPEND problems "  ${object}: ${count} fused multiply-adds (the first: ${first})\n")
  endif()
endforeach()
if(problems)
  message(FATAL_ERROR "fused multiply-adds in the core, where -ffp-contract=off allows none:\n"
                      "${problems}")
endif()
list(LENGTH objects checked)
message(STATUS "${checked} objects of the core disassembled: no fused multiply-add")
