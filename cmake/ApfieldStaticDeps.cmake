# apfield::cairo (Cairo for the 2D renderer), apfield::yaml (yaml-cpp for scenario files) and the
# C libraries under them: apfield::freetype, apfield::fontconfig, apfield::png, apfield::zlib,
# apfield::gif, apfield::webp and apfield::md.
#
# A figure is a short-lived process, so start-up counts: loading and relocating shared libraries
# was a third of a cold `apfield render`. Debian's -dev packages also ship static archives
# (libcairo.a, libpixman-1.a, libyaml-cpp.a, libfreetype.a, libpng16.a, libz.a, libgif.a,
# libwebp.a, ...). Linking them leaves out Cairo's X11 backend and the dozen X libraries it pulls
# in, which a headless tool never uses, and with libstdc++ linked statically into the executable
# no C++ shared library is left to relocate: together about 7 ms of a 35 ms cold figure
# (hyperfine, bench/figure_vs_matplotlib). Linking the C libraries statically too leaves the
# executable needing glibc alone: `apfield render` no longer maps giflib, libwebp, libmd or
# libpng, which only `animate`, `report` and `compare` use, and nothing is looked up by symbol
# at start-up but glibc's few dozen functions (about 10 % of the cold figure's CPU time, measured
# with perf stat). The shared libraries remain the fallback, and APFIELD_STATIC_DEPS=OFF selects
# them.
option(APFIELD_STATIC_DEPS "Link Debian's static archives of Cairo, yaml-cpp and the C libraries"
       ON)
pkg_check_modules(Fontconfig REQUIRED IMPORTED_TARGET fontconfig)
pkg_check_modules(Png REQUIRED IMPORTED_TARGET libpng)
pkg_check_modules(Zlib REQUIRED IMPORTED_TARGET zlib)

# apfield_dependency(NAME SHARED TARGET ARCHIVES LIB... [DEPENDS TARGET...]): apfield::NAME, the
# static archives libLIB.a, each needing the next and the last needing DEPENDS, when
# APFIELD_STATIC_DEPS is on and every archive is installed; else the shared pkg-config TARGET. The
# archives are imported targets, not paths, so that CMake orders them after the code that uses
# them on every link line. Installed (ApfieldInstall), apfield::NAME is the shared library: the
# archives serve the executable's start-up, and a program that embeds apfield links as it likes.
# A target of the build with APFIELD_SHARED_DEPS set (the Python module, a shared object into
# which Debian's non-PIC archives cannot go) links the shared libraries too.
function(apfield_dependency name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "SHARED" "ARCHIVES;DEPENDS")
  add_library(apfield_${name} INTERFACE)
  add_library(apfield::${name} ALIAS apfield_${name})
  set(found ON)
  foreach(lib IN LISTS arg_ARCHIVES)
    find_library(APFIELD_${lib}_ARCHIVE NAMES lib${lib}.a)
    if(NOT APFIELD_${lib}_ARCHIVE)
      set(found OFF)
    endif()
  endforeach()
  if(NOT (APFIELD_STATIC_DEPS AND found))
    message(STATUS "${name}: shared")
    target_link_libraries(apfield_${name} INTERFACE ${arg_SHARED})
    return()
  endif()
  list(TRANSFORM arg_ARCHIVES REPLACE "(.+)" "lib\\1.a" OUTPUT_VARIABLE archive_names)
  list(JOIN archive_names " " archive_names)
  message(STATUS "${name}: static (${archive_names})")
  set(needs ${arg_DEPENDS})
  list(REVERSE arg_ARCHIVES)
  foreach(lib IN LISTS arg_ARCHIVES)
    add_library(apfield_${lib}_archive STATIC IMPORTED)
    set_target_properties(apfield_${lib}_archive PROPERTIES
      IMPORTED_LOCATION ${APFIELD_${lib}_ARCHIVE} INTERFACE_LINK_LIBRARIES "${needs}")
    set(needs apfield_${lib}_archive)
  endforeach()
  target_include_directories(apfield_${name} SYSTEM INTERFACE
    $<BUILD_INTERFACE:$<TARGET_PROPERTY:${arg_SHARED},INTERFACE_INCLUDE_DIRECTORIES>>)
  target_link_libraries(apfield_${name} INTERFACE
    $<BUILD_INTERFACE:$<IF:$<BOOL:$<TARGET_PROPERTY:APFIELD_SHARED_DEPS>>,${arg_SHARED},${needs}>>
    $<INSTALL_INTERFACE:${arg_SHARED}>)
endfunction()

apfield_dependency(zlib SHARED PkgConfig::Zlib ARCHIVES z)
apfield_dependency(png SHARED PkgConfig::Png ARCHIVES png16 DEPENDS apfield::zlib m)
apfield_dependency(freetype SHARED PkgConfig::Freetype ARCHIVES freetype brotlidec brotlicommon
                   DEPENDS apfield::png apfield::zlib m)
apfield_dependency(fontconfig SHARED PkgConfig::Fontconfig ARCHIVES fontconfig expat
                   DEPENDS apfield::freetype m)
apfield_dependency(gif SHARED PkgConfig::Gif ARCHIVES gif)
apfield_dependency(webp SHARED PkgConfig::WebP ARCHIVES webpmux webp DEPENDS Threads::Threads m)
apfield_dependency(md SHARED PkgConfig::Md ARCHIVES md)
apfield_dependency(cairo SHARED PkgConfig::Cairo ARCHIVES cairo pixman-1
                   DEPENDS apfield::freetype apfield::fontconfig apfield::png apfield::zlib
                           Threads::Threads m)

find_library(APFIELD_YAML_ARCHIVE NAMES libyaml-cpp.a)
add_library(apfield_yaml INTERFACE)
add_library(apfield::yaml ALIAS apfield_yaml)
if(APFIELD_STATIC_DEPS AND APFIELD_YAML_ARCHIVE)
  get_target_property(yaml_includes yaml-cpp INTERFACE_INCLUDE_DIRECTORIES)
  target_include_directories(apfield_yaml SYSTEM INTERFACE "$<BUILD_INTERFACE:${yaml_includes}>")
  target_link_libraries(apfield_yaml INTERFACE
    $<BUILD_INTERFACE:$<IF:$<BOOL:$<TARGET_PROPERTY:APFIELD_SHARED_DEPS>>,yaml-cpp,${APFIELD_YAML_ARCHIVE}>>
    $<INSTALL_INTERFACE:yaml-cpp>)
else()
  target_link_libraries(apfield_yaml INTERFACE yaml-cpp)
endif()
