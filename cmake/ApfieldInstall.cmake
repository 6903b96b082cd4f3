# `cmake --install`: the executable, the layers' static libraries and headers, a CMake package
# (find_package(apfield) gives apfield::core, apfield::figure, ...), a pkg-config file for the
# core, the man pages and the bash completion. `cpack -G DEB` packs the same tree (ApfieldPackage).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(apfield_layers core figure render2d render3d io report compare)
set(apfield_config_dir ${CMAKE_INSTALL_LIBDIR}/cmake/apfield)

foreach(layer IN LISTS apfield_layers)
  set_target_properties(apfield_${layer} PROPERTIES EXPORT_NAME ${layer})
endforeach()
list(TRANSFORM apfield_layers PREPEND apfield_ OUTPUT_VARIABLE apfield_layer_targets)

# The libraries are static, so their private dependencies are part of the export: the flag
# targets (empty outside apfield's build) and the C libraries, which a consumer links shared
# (ApfieldStaticDeps: the archives are for the executable's start-up only).
set(apfield_link_details warnings determinism fuzz_coverage zlib png freetype webp md cairo yaml)
list(TRANSFORM apfield_link_details PREPEND apfield_ OUTPUT_VARIABLE apfield_detail_targets)
install(TARGETS apfield ${apfield_layer_targets} ${apfield_detail_targets}
        EXPORT apfield_targets
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        FILE_SET HEADERS DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT apfield_targets NAMESPACE apfield:: FILE apfieldTargets.cmake
        DESTINATION ${apfield_config_dir})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/apfieldConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/apfieldConfig.cmake
                              INSTALL_DESTINATION ${apfield_config_dir})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/apfieldConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/apfieldConfig.cmake
              ${PROJECT_BINARY_DIR}/apfieldConfigVersion.cmake
        DESTINATION ${apfield_config_dir})

# pkg-config: the core alone, the layer a program without CMake most likely wants (the drawing
# layers need the C libraries, which the CMake package brings along).
# The way up from the .pc file to the prefix: ../.. for lib/pkgconfig, one more for Debian's
# lib/x86_64-linux-gnu/pkgconfig.
file(RELATIVE_PATH apfield_pkgconfig_to_prefix "/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/")
string(REGEX REPLACE "/$" "" apfield_pkgconfig_to_prefix "${apfield_pkgconfig_to_prefix}")
configure_file(${PROJECT_SOURCE_DIR}/cmake/apfield-core.pc.in
               ${PROJECT_BINARY_DIR}/apfield-core.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/apfield-core.pc
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

# The man pages, written by help2man from each command's --help when the executable is built, so
# that a page cannot say other than the program does. Without help2man (scripts/setup installs
# it) there are none, and the install.prefix test says so.
find_program(APFIELD_HELP2MAN help2man)
if(APFIELD_HELP2MAN)
  set(apfield_subcommands simulate render animate report compare basin merge sweep)
  # A page is dated by the sources, not by the day it was built, so that two builds of one commit
  # give the same pages and package: SOURCE_DATE_EPOCH when the builder sets it (as Debian's
  # tools do), else the last commit's time, else (a tarball without .git) help2man's today.
  set(apfield_source_date "$ENV{SOURCE_DATE_EPOCH}")
  find_package(Git QUIET)
  if(apfield_source_date STREQUAL "" AND Git_FOUND)
    execute_process(COMMAND ${GIT_EXECUTABLE} log -1 --format=%ct
                    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} OUTPUT_VARIABLE apfield_source_date
                    OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  endif()
  set(apfield_man_dir ${PROJECT_BINARY_DIR}/man/man1)
  set(apfield_man_pages ${apfield_man_dir}/apfield.1)
  foreach(subcommand IN LISTS apfield_subcommands)
    list(APPEND apfield_man_pages ${apfield_man_dir}/apfield-${subcommand}.1)
  endforeach()
  add_custom_command(
    OUTPUT ${apfield_man_pages}
    COMMAND ${CMAKE_COMMAND} -DAPFIELD=$<TARGET_FILE:apfield> -DHELP2MAN=${APFIELD_HELP2MAN}
            -DVERSION=${PROJECT_VERSION} -DSOURCE_DATE=${apfield_source_date}
            "-DSUBCOMMANDS=${apfield_subcommands}"
            -DOUT_DIR=${apfield_man_dir} -P ${PROJECT_SOURCE_DIR}/cmake/ApfieldManPages.cmake
    DEPENDS apfield ${PROJECT_SOURCE_DIR}/cmake/ApfieldManPages.cmake
    COMMENT "Writing the man pages from apfield's --help"
    VERBATIM)
  add_custom_target(apfield_man_pages ALL DEPENDS ${apfield_man_pages})
  install(FILES ${apfield_man_pages} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
else()
  message(STATUS "help2man not found: no man pages (apt-get install help2man)")
endif()

install(FILES ${PROJECT_SOURCE_DIR}/scripts/completion/apfield.bash
        DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions RENAME apfield)

# The Python module, into the prefix's site-packages (APFIELD_PYTHON_INSTALL_DIR, cmake/ApfieldPython).
if(TARGET apfield_python)
  install(TARGETS apfield_python LIBRARY DESTINATION ${APFIELD_PYTHON_INSTALL_DIR})
endif()
