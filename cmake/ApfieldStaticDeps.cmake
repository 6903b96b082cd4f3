# apfield::cairo (Cairo for the 2D renderer) and apfield::yaml (yaml-cpp for scenario files).
#
# A figure is a short-lived process, so start-up counts: loading and relocating shared libraries
# was a third of a cold `apfield render`. Debian's -dev packages also ship static archives
# (libcairo.a, libpixman-1.a, libyaml-cpp.a). Linking them leaves out Cairo's X11 backend and the
# dozen X libraries it pulls in, which a headless tool never uses, and with libstdc++ linked
# statically into the executable no C++ shared library is left to relocate: together about 7 ms
# of a 35 ms cold figure (hyperfine, bench/figure_vs_matplotlib). The shared libraries remain the
# fallback, and APFIELD_STATIC_DEPS=OFF selects them.
option(APFIELD_STATIC_DEPS "Link Debian's static Cairo, pixman and yaml-cpp archives" ON)
find_library(APFIELD_CAIRO_ARCHIVE NAMES libcairo.a)
find_library(APFIELD_PIXMAN_ARCHIVE NAMES libpixman-1.a)
pkg_check_modules(Fontconfig REQUIRED IMPORTED_TARGET fontconfig)
pkg_check_modules(Png REQUIRED IMPORTED_TARGET libpng)
pkg_check_modules(Zlib REQUIRED IMPORTED_TARGET zlib)

add_library(apfield_cairo INTERFACE)
add_library(apfield::cairo ALIAS apfield_cairo)
if(APFIELD_STATIC_DEPS AND APFIELD_CAIRO_ARCHIVE AND APFIELD_PIXMAN_ARCHIVE)
  message(STATUS "Cairo: static (${APFIELD_CAIRO_ARCHIVE})")
  target_include_directories(apfield_cairo SYSTEM INTERFACE ${Cairo_INCLUDE_DIRS})
  target_link_libraries(apfield_cairo INTERFACE
    ${APFIELD_CAIRO_ARCHIVE} ${APFIELD_PIXMAN_ARCHIVE}
    PkgConfig::Freetype PkgConfig::Fontconfig PkgConfig::Png PkgConfig::Zlib Threads::Threads m)
else()
  message(STATUS "Cairo: shared")
  target_link_libraries(apfield_cairo INTERFACE PkgConfig::Cairo)
endif()

find_library(APFIELD_YAML_ARCHIVE NAMES libyaml-cpp.a)
add_library(apfield_yaml INTERFACE)
add_library(apfield::yaml ALIAS apfield_yaml)
if(APFIELD_STATIC_DEPS AND APFIELD_YAML_ARCHIVE)
  get_target_property(yaml_includes yaml-cpp INTERFACE_INCLUDE_DIRECTORIES)
  target_include_directories(apfield_yaml SYSTEM INTERFACE ${yaml_includes})
  target_link_libraries(apfield_yaml INTERFACE ${APFIELD_YAML_ARCHIVE})
else()
  target_link_libraries(apfield_yaml INTERFACE yaml-cpp)
endif()
