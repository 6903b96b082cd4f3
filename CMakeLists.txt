cmake_minimum_required(VERSION 3.25)
project(apfield VERSION 0.1.0 DESCRIPTION "Artificial potential field navigation: simulate and draw"
        LANGUAGES CXX)

# Tests and benchmarks are for apfield's own developers, not for projects that embed it.
option(APFIELD_BUILD_TESTS "Build apfield's tests" ${PROJECT_IS_TOP_LEVEL})
option(APFIELD_BUILD_BENCHMARKS "Build apfield's benchmarks" ${PROJECT_IS_TOP_LEVEL})
option(APFIELD_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
# `cmake --install`, its CMake package and man pages, and `cpack`: not forced on a project that
# builds apfield as part of its own.
option(APFIELD_INSTALL "Install rules, CMake package, man pages and cpack" ${PROJECT_IS_TOP_LEVEL})
# The core alone builds with Eigen and a C++20 compiler: for cross builds (tests/portability) and
# for robots that need the simulator without the figures.
option(APFIELD_CORE_ONLY "Build only the simulation core and its tests" OFF)
# The batch kernel's AVX2 and AVX-512 builds, chosen at run time by what the processor has: on by
# default when the build targets x86-64; without them the baseline build runs alone.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
  set(apfield_x86_64 ON)
else()
  set(apfield_x86_64 OFF)
endif()
option(APFIELD_SIMD "Build the batch kernel for AVX2 and AVX-512 too (x86-64 only)" ${apfield_x86_64})
if(APFIELD_SIMD AND NOT apfield_x86_64)
  message(FATAL_ERROR "APFIELD_SIMD builds for x86-64 instruction sets, and this build targets "
                      "${CMAKE_SYSTEM_PROCESSOR}: configure with -DAPFIELD_SIMD=OFF")
endif()

list(APPEND CMAKE_MODULE_PATH "${PROJECT_SOURCE_DIR}/cmake")
include(ApfieldWarnings)
include(ApfieldFuzzing)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)
if(NOT APFIELD_CORE_ONLY)
  find_package(yaml-cpp 0.7 REQUIRED)
  find_package(CLI11 2 REQUIRED)
  find_package(nlohmann_json 3 REQUIRED)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(Cairo REQUIRED IMPORTED_TARGET cairo>=1.16 cairo-pdf cairo-ft)
  pkg_check_modules(Freetype REQUIRED IMPORTED_TARGET freetype2)
  pkg_check_modules(Md REQUIRED IMPORTED_TARGET libmd)
  # Animations: animated WebP (libwebp's mux library; demux reads them in tests). giflib reads the
  # GIFs back in tests; apfield writes them itself.
  pkg_check_modules(Gif REQUIRED IMPORTED_TARGET libgif)
  pkg_check_modules(WebP REQUIRED IMPORTED_TARGET libwebp libwebpmux)
  pkg_check_modules(WebPDemux REQUIRED IMPORTED_TARGET libwebpdemux)
  include(ApfieldStaticDeps)

  # Every figure is drawn with this one font file, so that text looks and measures the same on
  # every machine (Debian: fonts-dejavu-core).
  set(APFIELD_FONT_FILE "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf"
      CACHE FILEPATH "The TrueType font figures are drawn with")
  if(NOT EXISTS "${APFIELD_FONT_FILE}")
    message(FATAL_ERROR "Figure font ${APFIELD_FONT_FILE} not found: apt-get install fonts-dejavu-core")
  endif()
endif()
include(ApfieldPython)

add_subdirectory(src)

if(APFIELD_INSTALL AND NOT APFIELD_CORE_ONLY)
  include(ApfieldInstall)
  include(ApfieldPackage)
endif()

if(NOT APFIELD_CORE_ONLY)
  add_custom_target(figures
    COMMAND apfield report --figures ${PROJECT_SOURCE_DIR}/figures --out ${PROJECT_BINARY_DIR}/report
    DEPENDS apfield
    COMMENT "Rendering the figure set into ${PROJECT_BINARY_DIR}/report"
    VERBATIM)
endif()

if(APFIELD_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
  if(APFIELD_INSTALL AND NOT APFIELD_CORE_ONLY)
    add_subdirectory(tests/install)
  endif()
endif()

if(APFIELD_BUILD_BENCHMARKS AND NOT APFIELD_CORE_ONLY)
  add_subdirectory(bench)
endif()
