configure_file(version.h.in ${PROJECT_BINARY_DIR}/generated/apfield/version.h @ONLY)

# The Python module is a shared object that the layers' static libraries are linked into, so their
# code must be position-independent. Without semantic interposition (which no one does to
# apfield's functions) the compiler inlines and optimises them as it does for the executable.
if(apfield_python_enabled)
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  add_compile_options(-fno-semantic-interposition)
endif()

# apfield_layer_headers(TARGET LAYER): the target's public headers are those of
# include/apfield/LAYER/, and only those (tests/layering/check_layers.cmake keeps each layer to
# the layers below it).
function(apfield_layer_headers target layer)
  file(GLOB headers CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/include/apfield/${layer}/*.h")
  target_sources(${target} PUBLIC
    FILE_SET HEADERS BASE_DIRS "${PROJECT_SOURCE_DIR}/include" FILES ${headers})
endfunction()

# The simulation core: Eigen and the standard library only.
add_library(apfield_core
  core/basin.cpp
  core/batch_kernel_baseline.cpp
  core/batch_simulation.cpp
  core/metric.cpp
  core/number_format.cpp
  core/obstacle.cpp
  core/obstacle_map.cpp
  core/obstacle_index.cpp
  core/occupancy_grid.cpp
  core/controller.cpp
  core/critical_points.cpp
  core/distance_transform.cpp
  core/error.cpp
  core/field_grid.cpp
  core/outcome.cpp
  core/outcome_detection.cpp
  core/platform.cpp
  core/potential.cpp
  core/robot.cpp
  core/workspace.cpp
  core/sweep_simulation.cpp
  core/swept_collision.cpp
  core/simulation.cpp
  core/trajectory.cpp)
add_library(apfield::core ALIAS apfield_core)
target_compile_features(apfield_core PUBLIC cxx_std_20)
apfield_layer_headers(apfield_core core)
target_include_directories(apfield_core PUBLIC $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/generated>)
target_link_libraries(apfield_core
  PUBLIC Eigen3::Eigen Threads::Threads
  PRIVATE apfield::warnings apfield::determinism)
# The batch kernel alone is built for speed: fast-math lets GCC call glibc's vector cos, sin and
# atan2 (libmvec), but glibc declares them only while __FAST_MATH__ is defined, and GCC stops
# defining it once -fno-finite-math-only brings back the NaN and infinity semantics that the
# divergence checks need, so the macro is set by hand. No FMA contraction, as everywhere else.
# glibc offers the vector declarations to GCC only, and in Debian 12's glibc (2.36) for x86-64
# only (aarch64's came in 2.38): under Clang (the sanitize build) and on aarch64 the kernel calls
# the scalar functions: slower, and as fast-math allows, different in the last bits.
# Clang 14 turns -ffast-math into LLVM's unsafe-fp-math, under which its x86 back end fuses
# multiplies and adds into FMA instructions whatever -ffp-contract says (llvm-project issue 53941):
# the AVX-512 build had 59 of them. Clang sets unsafe-fp-math only while approximate functions are
# allowed too, which the kernel has no use for under Clang (no libmvec there), so they are off.
set(apfield_kernel_options -O3 -ffast-math -fno-finite-math-only -ffp-contract=off
    $<$<CXX_COMPILER_ID:GNU>:-D__FAST_MATH__> $<$<CXX_COMPILER_ID:Clang>:-fno-approx-func>)
set_source_files_properties(core/batch_kernel_baseline.cpp PROPERTIES
  COMPILE_OPTIONS "${apfield_kernel_options}")
# APFIELD_SIMD adds a build of the kernel per wider x86-64 instruction set; batch_simulation.cpp
# runs the widest the processor has (platform.h).
if(APFIELD_SIMD)
  target_sources(apfield_core PRIVATE core/batch_kernel_avx2.cpp core/batch_kernel_avx512.cpp)
  set_source_files_properties(core/batch_kernel_avx2.cpp PROPERTIES
    COMPILE_OPTIONS "${apfield_kernel_options};-mavx2")
  set_source_files_properties(core/batch_kernel_avx512.cpp PROPERTIES
    COMPILE_OPTIONS "${apfield_kernel_options};-march=x86-64-v4;-mprefer-vector-width=512")
endif()
set_source_files_properties(core/batch_simulation.cpp PROPERTIES
  COMPILE_DEFINITIONS "APFIELD_SIMD=$<BOOL:${APFIELD_SIMD}>")

if(APFIELD_CORE_ONLY)
  return()
endif()

# The data-only figure description, its layout, and building it from scenarios and results.
add_library(apfield_figure
  figure/animation_builder.cpp
  figure/annotation_layout.cpp
  figure/basin_figure.cpp
  figure/color.cpp
  figure/colormap_data.cpp
  figure/contours.cpp
  figure/figure_builder.cpp
  figure/figure_layout.cpp
  figure/figure_style.cpp
  figure/image_format.cpp
  figure/metric_label.cpp
  figure/parameters.cpp
  figure/sweep_figure.cpp
  figure/ticks.cpp)
add_library(apfield::figure ALIAS apfield_figure)
apfield_layer_headers(apfield_figure figure)
target_link_libraries(apfield_figure
  PUBLIC apfield::core
  PRIVATE apfield::warnings apfield::determinism)

# Cairo: a Figure in, PNG / SVG / PDF bytes out. Knows nothing of scenarios or the simulator.
add_library(apfield_render2d
  render2d/animation.cpp
  render2d/cairo_canvas.cpp
  render2d/svg_canvas.cpp
  render2d/draw.cpp
  render2d/font.cpp
  render2d/gif_encoder.cpp
  render2d/gif_lzw.cpp
  render2d/palette.cpp
  render2d/pixel_buffer.cpp
  render2d/png_writer.cpp
  render2d/render2d.cpp
  render2d/webp_encoder.cpp)
add_library(apfield::render2d ALIAS apfield_render2d)
apfield_layer_headers(apfield_render2d render2d)
target_link_libraries(apfield_render2d
  PUBLIC apfield::figure
  PRIVATE apfield::cairo apfield::freetype apfield::zlib apfield::webp
          Threads::Threads apfield::warnings apfield::determinism)
target_compile_definitions(apfield_render2d PRIVATE APFIELD_FONT_FILE="${APFIELD_FONT_FILE}")

# Scenario files and occupancy maps in (YAML, PGM, PNG), trajectories and metrics out (CSV, JSON).
add_library(apfield_io
  io/atomic_file.cpp
  io/annotation_section.cpp
  io/basin_shards.cpp
  io/figure_section.cpp
  io/key_path.cpp
  io/map_image.cpp
  io/map_png_reader.cpp
  io/occupancy_map.cpp
  io/pgm_reader.cpp
  io/study_output.cpp
  io/sweep_section.cpp
  io/run_output.cpp
  io/scenario_file.cpp
  io/yaml_reader.cpp)
add_library(apfield::io ALIAS apfield_io)
apfield_layer_headers(apfield_io io)
target_link_libraries(apfield_io
  PUBLIC apfield::core apfield::figure
  PRIVATE apfield::yaml apfield::png nlohmann_json::nlohmann_json PkgConfig::Zlib Threads::Threads
          apfield::warnings apfield::determinism apfield::fuzz_coverage)


# The figure set: scenario files rendered to disk, the gallery, the manifest and the report.
add_library(apfield_report
  report/gallery.cpp
  report/manifest.cpp
  report/render_scenario.cpp
  report/sections.cpp
  report/report.cpp
  report/scenario_animation.cpp
  report/study.cpp
  report/surface_figure.cpp)
add_library(apfield::report ALIAS apfield_report)
apfield_layer_headers(apfield_report report)
target_link_libraries(apfield_report
  PUBLIC apfield::io apfield::render2d apfield::render3d
  PRIVATE apfield::md nlohmann_json::nlohmann_json Threads::Threads apfield::warnings)

# Offscreen 3D views through OpenGL 3.3 core: OSMesa or EGL surfaceless, chosen at run time.
add_library(apfield_render3d
  render3d/gl_context.cpp
  render3d/render3d.cpp)
add_library(apfield::render3d ALIAS apfield_render3d)
apfield_layer_headers(apfield_render3d render3d)
target_link_libraries(apfield_render3d
  PUBLIC apfield::figure
  PRIVATE ${CMAKE_DL_LIBS} apfield::warnings)

# Image comparison for snapshot tests: PNG files in, metrics and a diff image out.
add_library(apfield_compare
  compare/baseline_update.cpp
  compare/file_copy.cpp
  compare/folder_compare.cpp
  compare/folder_report.cpp
  compare/folder_summary.cpp
  compare/image_compare.cpp
  compare/markup.cpp
  compare/png_rows.cpp)
add_library(apfield::compare ALIAS apfield_compare)
apfield_layer_headers(apfield_compare compare)
target_link_libraries(apfield_compare
  PUBLIC apfield::core
  PRIVATE apfield::png nlohmann_json::nlohmann_json apfield::warnings apfield::fuzz_coverage)

add_executable(apfield
  cli/animate_command.cpp
  cli/command.cpp
  cli/compare_command.cpp
  cli/long_run.cpp
  cli/main.cpp
  cli/render_command.cpp
  cli/report_command.cpp
  cli/simulate_command.cpp
  cli/study_commands.cpp)
# The command line only parses options and prints. Each command file instantiates CLI11's templates,
# which compile in half the time at -O1; nothing there is hot.
target_compile_options(apfield PRIVATE $<$<CONFIG:Release,RelWithDebInfo,MinSizeRel>:-O1>)
target_link_libraries(apfield PRIVATE apfield::report apfield::compare CLI11::CLI11
                                      nlohmann_json::nlohmann_json apfield::warnings)
if(APFIELD_STATIC_DEPS)
  # See cmake/ApfieldStaticDeps.cmake: no C++ shared library to load at start-up. Nor is the
  # executable position-independent: a PIE applies 6,000 relative relocations at each start, and
  # writing them faults in the pages that hold them (about 4 % of a cold figure's CPU time).
  target_link_options(apfield PRIVATE -static-libstdc++ -static-libgcc -no-pie)
endif()

# The Python module `apfield`: converts between Python and the layers' structs and calls them, as
# the command line does. Built into python/ of the build tree, so that PYTHONPATH=BUILD/python
# imports it from there.
if(apfield_python_enabled)
  pybind11_add_module(apfield_python MODULE NO_EXTRAS
    python/basin_object.cpp
    python/input_error.cpp
    python/long_call.cpp
    python/module.cpp
    python/run_object.cpp)
  set_target_properties(apfield_python PROPERTIES
    OUTPUT_NAME apfield
    LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python
    APFIELD_SHARED_DEPS ON)
  target_link_libraries(apfield_python PRIVATE apfield::report apfield::compare Python3::NumPy
                                               apfield::warnings)
  # The layers' symbols stay inside the module, where no other extension can clash with them.
  target_link_options(apfield_python PRIVATE -Wl,--exclude-libs,ALL)
endif()
