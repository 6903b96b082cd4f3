# Fails when a file of one layer includes a header of a layer it may not use, so that the layering
# of docs/overview.md cannot rot. Run as: cmake -DSOURCE_DIR=<repository> -P check_layers.cmake
#
# The one table of which layer may use which: a layer's own folder under src/ and
# include/apfield/, and the layers listed after it. It matches the targets' link libraries in
# src/CMakeLists.txt.
cmake_minimum_required(VERSION 3.25)
set(layers core figure render2d render3d io report compare cli)
set(uses_core)
set(uses_figure core)
set(uses_render2d core figure)
set(uses_render3d core figure)
set(uses_io core figure)
set(uses_report core figure render2d render3d io)
set(uses_compare core)
set(uses_cli core figure render2d render3d io report compare)

file(GLOB_RECURSE files RELATIVE "${SOURCE_DIR}"
     "${SOURCE_DIR}/src/*.h" "${SOURCE_DIR}/src/*.cpp" "${SOURCE_DIR}/src/*.inc"
     "${SOURCE_DIR}/include/apfield/*.h")
set(problems "")
foreach(file IN LISTS files)
  if(file MATCHES "^(src|include/apfield)/([a-z0-9]+)/")
    set(layer "${CMAKE_MATCH_2}")
  else()
    continue()
  endif()
  if(NOT layer IN_LIST layers)
    string(APPEND problems "  ${file}: folder '${layer}' is no layer of the table\n")
    continue()
  endif()
  file(STRINGS "${SOURCE_DIR}/${file}" includes REGEX "^#include \"")
  foreach(line IN LISTS includes)
    string(REGEX REPLACE "^#include \"([^\"]+)\".*" "\\1" header "${line}")
    if(header MATCHES "^apfield/([a-z0-9]+)/")
      set(used "${CMAKE_MATCH_1}")
      if(NOT used STREQUAL layer AND NOT used IN_LIST uses_${layer})
        string(APPEND problems "  ${file}: ${layer} may not include ${header}\n")
      endif()
    elseif(header MATCHES "^apfield/")
      if(NOT header STREQUAL "apfield/version.h")
        string(APPEND problems "  ${file}: ${header} is in no layer's folder\n")
      endif()
    elseif(header MATCHES "/")
      # A private header of another folder would be a way round the table.
      string(APPEND problems "  ${file}: includes ${header}: private headers only from its own folder\n")
    endif()
  endforeach()
endforeach()
if(problems)
  message(FATAL_ERROR "Includes that break the layering:\n${problems}")
endif()
list(LENGTH files count)
message(STATUS "layering: ${count} files, every include within its layer's allowed ones")
