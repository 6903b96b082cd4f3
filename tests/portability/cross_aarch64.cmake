# cmake -DSOURCE_DIR=... -DBINARY_DIR=... [-DGENERATOR=...] -P cross_aarch64.cmake
#
# Proves that the core is portable: configures a core-only build (APFIELD_CORE_ONLY) of the
# project for aarch64 with cmake/toolchains/aarch64-linux-gnu.cmake, which leaves APFIELD_SIMD
# off, builds apfield_core and core_tests with GoogleTest from source, and runs every core test
# under qemu-user. The build directory is kept, so that a second run rebuilds only what changed.

foreach(tool aarch64-linux-gnu-g++ qemu-aarch64)
  find_program(found_${tool} ${tool})
  if(NOT found_${tool})
    message(FATAL_ERROR "${tool} not found: scripts/setup --portability installs "
                        "g++-aarch64-linux-gnu and qemu-user")
  endif()
endforeach()
set(googletest /usr/src/googletest)
if(NOT EXISTS ${googletest}/CMakeLists.txt)
  message(FATAL_ERROR "GoogleTest sources not found in ${googletest}: scripts/setup installs "
                      "libgtest-dev, which brings them")
endif()

if(GENERATOR)
  set(generator -G ${GENERATOR})
endif()
execute_process(
  COMMAND ${CMAKE_COMMAND} -S ${SOURCE_DIR} -B ${BINARY_DIR} ${generator}
          -DCMAKE_TOOLCHAIN_FILE=${SOURCE_DIR}/cmake/toolchains/aarch64-linux-gnu.cmake
          -DCMAKE_BUILD_TYPE=Release -DAPFIELD_CORE_ONLY=ON -DAPFIELD_WARNINGS_AS_ERRORS=ON
          -DAPFIELD_GOOGLETEST_SOURCE_DIR=${googletest}
  COMMAND_ERROR_IS_FATAL ANY)
execute_process(COMMAND ${CMAKE_COMMAND} --build ${BINARY_DIR} --parallel 2
                COMMAND_ERROR_IS_FATAL ANY)
execute_process(COMMAND ${CMAKE_CTEST_COMMAND} --test-dir ${BINARY_DIR} --parallel 2
                        --output-on-failure --no-tests=error
                COMMAND_ERROR_IS_FATAL ANY)
