cmake_minimum_required(VERSION 3.25)
project(apfield VERSION 0.1.0 DESCRIPTION "Artificial potential field navigation: simulate and draw"
        LANGUAGES CXX)

# Tests and benchmarks are for apfield's own developers, not for projects that embed it.
option(APFIELD_BUILD_TESTS "Build apfield's tests" ${PROJECT_IS_TOP_LEVEL})
option(APFIELD_BUILD_BENCHMARKS "Build apfield's benchmarks" ${PROJECT_IS_TOP_LEVEL})
option(APFIELD_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)

list(APPEND CMAKE_MODULE_PATH "${PROJECT_SOURCE_DIR}/cmake")
include(ApfieldWarnings)
include(ApfieldFuzzing)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp 0.7 REQUIRED)
find_package(CLI11 2 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(PkgConfig REQUIRED)
find_package(Threads REQUIRED)
pkg_check_modules(Cairo REQUIRED IMPORTED_TARGET cairo>=1.16 cairo-pdf cairo-svg cairo-ft)
pkg_check_modules(Freetype REQUIRED IMPORTED_TARGET freetype2)
include(ApfieldStaticDeps)
pkg_check_modules(Md REQUIRED IMPORTED_TARGET libmd)
# Animations: GIF (giflib) and animated WebP (libwebp's mux library; demux reads them in tests).
pkg_check_modules(Gif REQUIRED IMPORTED_TARGET libgif)
pkg_check_modules(WebP REQUIRED IMPORTED_TARGET libwebp libwebpmux)
pkg_check_modules(WebPDemux REQUIRED IMPORTED_TARGET libwebpdemux)

# Every figure is drawn with this one font file, so that text looks and measures the same on
# every machine (Debian: fonts-dejavu-core).
set(APFIELD_FONT_FILE "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf"
    CACHE FILEPATH "The TrueType font figures are drawn with")
if(NOT EXISTS "${APFIELD_FONT_FILE}")
  message(FATAL_ERROR "Figure font ${APFIELD_FONT_FILE} not found: apt-get install fonts-dejavu-core")
endif()

add_subdirectory(src)

add_custom_target(figures
  COMMAND apfield report --figures ${PROJECT_SOURCE_DIR}/figures --out ${PROJECT_BINARY_DIR}/report
  DEPENDS apfield
  COMMENT "Rendering the figure set into ${PROJECT_BINARY_DIR}/report"
  VERBATIM)

if(APFIELD_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(APFIELD_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
