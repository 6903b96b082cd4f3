# Installs the workflow validator pinned by package-lock.json (@action-validator/cli and its
# WebAssembly core, integrity hashes checked by npm) into PREFIX/node_modules, once per lock file:
# a later run with the same lock does nothing, offline. Nothing is installed globally. Run as:
#   cmake [-DNPM=<npm>] -DSOURCE_DIR=<tests/workflows> -DPREFIX=<build folder>
#         -P install_validator.cmake
cmake_minimum_required(VERSION 3.25)

set(lock "${SOURCE_DIR}/package-lock.json")
set(stamp "${PREFIX}/installed-lock.sha256")
set(cli "${PREFIX}/node_modules/@action-validator/cli/cli.mjs")
file(SHA256 "${lock}" wanted)
if(EXISTS "${stamp}" AND EXISTS "${cli}")
  file(READ "${stamp}" installed)
  if(installed STREQUAL wanted)
    message(STATUS "workflow validator: already installed in ${PREFIX} as ${lock} pins it")
    return()
  endif()
endif()

if(NOT NPM)
  find_program(NPM npm)
endif()
if(NOT NPM)
  message(FATAL_ERROR "workflow validator: npm not found; scripts/setup --workflows installs "
                      "Debian's nodejs and npm")
endif()
file(REMOVE "${stamp}")
file(MAKE_DIRECTORY "${PREFIX}")
file(COPY "${SOURCE_DIR}/package.json" "${lock}" DESTINATION "${PREFIX}")
# --ignore-scripts: the packages need no install scripts, so none of theirs runs here.
execute_process(
  COMMAND "${NPM}" ci --prefix "${PREFIX}" --ignore-scripts --prefer-offline --no-audit --no-fund
  RESULT_VARIABLE status OUTPUT_VARIABLE output ERROR_VARIABLE output)
if(NOT status EQUAL 0 OR NOT EXISTS "${cli}")
  message(FATAL_ERROR "workflow validator: npm ci could not install what ${lock} pins into "
                      "${PREFIX} (exit ${status}); it needs the npm registry, or npm's cache "
                      "from an earlier install:\n${output}")
endif()
file(WRITE "${stamp}" "${wanted}")
message(STATUS "workflow validator: installed in ${PREFIX}")
