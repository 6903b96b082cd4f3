# A cross build has no GoogleTest for its target installed: it builds GoogleTest from source
# (Debian's googletest package ships it in /usr/src/googletest).
set(APFIELD_GOOGLETEST_SOURCE_DIR "" CACHE PATH
    "GoogleTest sources to build the tests with, instead of the installed GoogleTest")
if(APFIELD_GOOGLETEST_SOURCE_DIR)
  add_subdirectory(${APFIELD_GOOGLETEST_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/googletest
                   EXCLUDE_FROM_ALL SYSTEM)
else()
  find_package(GTest REQUIRED)
endif()
include(GoogleTest)

# Fixtures shared by the tests of every layer: the lab's scenarios and trajectory files.
add_library(apfield_test_support STATIC support/batch_expectations.cpp support/field_checks.cpp
                                        support/lab_fixtures.cpp support/temporary_directory.cpp)
target_include_directories(apfield_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(apfield_test_support PUBLIC apfield::core GTest::gtest PRIVATE apfield::warnings)
target_compile_definitions(apfield_test_support PUBLIC
  APFIELD_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  APFIELD_FIGURES_DIR="${PROJECT_SOURCE_DIR}/figures")

# The whole-set tests (report, gallery, manifest, determinism) render every figure, which takes
# minutes under sanitizers: the sanitize preset runs them over one figure of each kind of output
# (testing::kRepresentativeFigures), the release suite over the whole set.
set(APFIELD_TEST_FIGURE_SET whole CACHE STRING
    "Figures the whole-set tests run over: whole or representative")
set_property(CACHE APFIELD_TEST_FIGURE_SET PROPERTY STRINGS whole representative)
if(NOT APFIELD_TEST_FIGURE_SET MATCHES "^(whole|representative)$")
  message(FATAL_ERROR "APFIELD_TEST_FIGURE_SET is '${APFIELD_TEST_FIGURE_SET}': "
                      "give whole or representative")
endif()
target_compile_definitions(apfield_test_support PRIVATE
  APFIELD_TEST_FIGURE_SET="${APFIELD_TEST_FIGURE_SET}")

# Sanitizers make a test case several times slower, so the sanitize preset raises this.
set(APFIELD_TEST_TIMEOUT 120 CACHE STRING "Seconds one GoogleTest case may take")

# apfield_add_test(NAME source... LIBRARIES lib...): one GoogleTest executable, its cases
# registered with CTest one by one.
function(apfield_add_test name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "LIBRARIES")
  add_executable(${name} ${arg_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE ${arg_LIBRARIES} apfield_test_support GTest::gtest_main
                                        apfield::warnings apfield::determinism)
  # The code under test is built as it ships; the tests' own code, mostly GoogleTest's macros,
  # compiles in two thirds of the time at -O1 and runs no slower that anyone would notice.
  target_compile_options(${name} PRIVATE $<$<CONFIG:Release,RelWithDebInfo,MinSizeRel>:-O1>)
  # Eight files to a translation unit (CMake's default batch): each file parses GoogleTest's,
  # Eigen's and apfield's headers, most of the time a cold build of the tests takes.
  set_target_properties(${name} PROPERTIES UNITY_BUILD ON)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT ${APFIELD_TEST_TIMEOUT})
endfunction()

# The layering: no file includes a header of a layer above its own.
add_test(NAME layering
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/layering/check_layers.cmake)

# The floating point: no object of the core holds a fused multiply-add (x86-64 builds, where the
# disassembly's mnemonics are known).
if(apfield_x86_64 AND CMAKE_OBJDUMP)
  add_test(NAME core_has_no_fused_multiply_add
           COMMAND ${CMAKE_COMMAND} -DOBJDUMP=${CMAKE_OBJDUMP}
                   "-DOBJECTS=$<JOIN:$<TARGET_OBJECTS:apfield_core>,|>"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/determinism/check_no_fused_multiply_add.cmake)
endif()

# The documents: every relative link leads to a file of the repository, and the README opens with
# the two commands it promises, the second being what .ci/run runs.
add_test(NAME docs_links
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_links.cmake)
add_test(NAME readme_commands
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_readme_commands.cmake)

apfield_add_test(core_tests
  core/basin_test.cpp
  core/batch_dynamics_test.cpp
  core/batch_map_test.cpp
  core/batch_simulation_test.cpp
  core/critical_points_test.cpp
  core/distance_transform_test.cpp
  core/error_test.cpp
  core/field_grid_test.cpp
  core/map_potential_test.cpp
  core/map_simulation_test.cpp
  core/obstacle_index_test.cpp
  core/obstacle_test.cpp
  core/occupancy_grid_test.cpp
  core/metric_test.cpp
  core/number_format_test.cpp
  core/outcome_detection_test.cpp
  core/outcome_test.cpp
  core/polygon_test.cpp
  core/potential_test.cpp
  core/robot_test.cpp
  core/scenario_test.cpp
  core/simulation_test.cpp
  core/swept_collision_test.cpp
  core/trajectory_test.cpp
  LIBRARIES apfield::core)

if(APFIELD_CORE_ONLY)
  return()
endif()

# The core on another processor: core and core_tests cross-compiled for aarch64 and run under
# qemu-user (scripts/setup --portability installs both). It takes minutes, so the release and
# sanitize presets leave label `portability` out and `ctest --preset portability` runs it.
add_test(NAME portability.aarch64
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DBINARY_DIR=${PROJECT_BINARY_DIR}/portability/aarch64
                 -DGENERATOR=${CMAKE_GENERATOR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/portability/cross_aarch64.cmake)
set_tests_properties(portability.aarch64 PROPERTIES LABELS portability TIMEOUT 1800)

# docs/commands.md's GNU parallel and Slurm examples, run as printed on a one-node Slurm cluster
# that the test starts (and installs, as root, when missing). It needs root and a minute or two,
# so only `ctest --preset slurm` runs label `slurm` (.ci/run does).
add_test(NAME slurm.docs_examples
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm/docs_examples.sh ${PROJECT_SOURCE_DIR}
                 $<TARGET_FILE:apfield> ${CMAKE_CURRENT_BINARY_DIR}/slurm)
set_tests_properties(slurm.docs_examples PROPERTIES LABELS slurm TIMEOUT 900 RUN_SERIAL TRUE)

# The GitHub Actions files against GitHub's schema, with the validator tests/workflows/
# package-lock.json pins (`scripts/setup --workflows` installs node and npm). The fixture installs
# it into this build folder once; with npm unreachable and nothing installed it fails, saying so.
# node and npm are looked for when the tests run, not at configure time: .ci/run installs them
# after the release build is configured.
# Label workflows, left out of the release, dev and sanitize presets so that the README's test
# command needs no Node.js: .ci/run runs `ctest --preset workflows`.
set(workflow_validator_prefix ${CMAKE_CURRENT_BINARY_DIR}/workflows)
add_test(NAME workflows.install_validator
         COMMAND ${CMAKE_COMMAND}
                 -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/workflows
                 -DPREFIX=${workflow_validator_prefix}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/workflows/install_validator.cmake)
set_tests_properties(workflows.install_validator PROPERTIES FIXTURES_SETUP workflow_validator
                                                           TIMEOUT 300 LABELS workflows)
add_test(NAME workflows.validate
         COMMAND ${CMAKE_COMMAND}
                 -DVALIDATOR=${workflow_validator_prefix}/node_modules/@action-validator/cli/cli.mjs
                 -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/workflows/validate_workflows.cmake)
set_tests_properties(workflows.validate PROPERTIES FIXTURES_REQUIRED workflow_validator
                                                   LABELS workflows)

# .ci/run's artifacts/summary.md, written by scripts/ci-summary over fixture JUnit files and
# snapshot results: a run that passed and one that failed in every way the summary reports.
add_test(NAME ci_summary
         COMMAND ${CMAKE_COMMAND} -DSUMMARY=${PROJECT_SOURCE_DIR}/scripts/ci-summary
                 -DFIXTURES=${CMAKE_CURRENT_SOURCE_DIR}/ci_summary
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/ci_summary
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/ci_summary/check_ci_summary.cmake)

apfield_add_test(io_tests
  io/atomic_file_test.cpp
  io/basin_shards_test.cpp
  io/figure_section_test.cpp
  io/figures_test.cpp
  io/key_path_test.cpp
  io/occupancy_map_test.cpp
  io/run_output_test.cpp
  io/scenario_file_test.cpp
  io/study_sections_test.cpp
  io/tb3_batch_test.cpp
  LIBRARIES apfield::io apfield::png nlohmann_json::nlohmann_json)
target_include_directories(io_tests PRIVATE ${PROJECT_SOURCE_DIR}/src/io)

apfield_add_test(figure_tests
  figure/animation_builder_test.cpp
  figure/annotation_layout_test.cpp
  figure/basin_figure_test.cpp
  figure/color_test.cpp
  figure/marks_test.cpp
  figure/contours_test.cpp
  figure/figure_builder_test.cpp
  figure/figure_layout_test.cpp
  figure/figure_style_test.cpp
  figure/map_figure_test.cpp
  figure/metric_label_test.cpp
  figure/parameters_test.cpp
  figure/study_figures_test.cpp
  figure/ticks_test.cpp
  LIBRARIES apfield::figure)

# libxml2 reads the SVG documents back, as the editors that open them would.
pkg_check_modules(Xml2 REQUIRED IMPORTED_TARGET libxml-2.0)

# libpng decodes rendered PNGs so that tests can check the colours of pixels.
# giflib and libwebp's demuxer read animations back, frame by frame, with their timing.
apfield_add_test(render2d_tests
  render2d/animation_test.cpp
  render2d/gif_lzw_test.cpp
  render2d/map_render_test.cpp
  render2d/palette_test.cpp
  render2d/png_pixels.cpp
  render2d/render2d_test.cpp
  render2d/svg_canvas_test.cpp
  LIBRARIES apfield::render2d apfield::compare apfield::png apfield::gif apfield::webp
            PkgConfig::WebPDemux PkgConfig::Xml2 PkgConfig::Cairo)
target_include_directories(render2d_tests PRIVATE ${PROJECT_SOURCE_DIR}/src/render2d)
# librsvg rasterises the SVGs, which must then look like Cairo's PNGs of the same figures.
find_program(RSVG_CONVERT rsvg-convert)
if(RSVG_CONVERT)
  target_compile_definitions(render2d_tests PRIVATE APFIELD_RSVG_CONVERT="${RSVG_CONVERT}")
else()
  message(WARNING "rsvg-convert not found (scripts/setup installs it): SVG raster checks skipped")
endif()

apfield_add_test(render3d_tests render3d/render3d_test.cpp LIBRARIES apfield::render3d)

# libpng decodes the surface figure so that a test can look at the marks drawn over the 3D view.
apfield_add_test(report_tests report/report_test.cpp report/surface_figure_test.cpp
  render2d/png_pixels.cpp
  LIBRARIES apfield::report nlohmann_json::nlohmann_json apfield::png)
target_include_directories(report_tests PRIVATE ${PROJECT_SOURCE_DIR}/src/report)

# The study pipeline, checked against the files the command line writes.
apfield_add_test(study_tests report/study_test.cpp LIBRARIES apfield::report)
target_compile_definitions(study_tests PRIVATE APFIELD_EXECUTABLE="$<TARGET_FILE:apfield>")
add_dependencies(study_tests apfield)

apfield_add_test(cli_tests cli/cli_test.cpp cli/exit_codes_test.cpp
  LIBRARIES apfield::core nlohmann_json::nlohmann_json)
target_include_directories(cli_tests PRIVATE ${PROJECT_SOURCE_DIR}/src/cli)
target_compile_definitions(cli_tests PRIVATE APFIELD_EXECUTABLE="$<TARGET_FILE:apfield>"
  APFIELD_SNAPSHOTS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/snapshots")
add_dependencies(cli_tests apfield)

# The Python module (docs/python.md), by pytest with the interpreter it was built for: one test per
# file of tests/python/, each checking the module against what the command line writes; and the
# examples of examples/python/, their figures written into this folder.
if(apfield_python_enabled)
  execute_process(COMMAND ${Python3_EXECUTABLE} -c "import pytest, matplotlib"
                  RESULT_VARIABLE python_test_modules_missing OUTPUT_QUIET ERROR_QUIET)
  if(python_test_modules_missing)
    message(WARNING "pytest or matplotlib not found for ${Python3_EXECUTABLE} (scripts/setup "
                    "installs python3-pytest and python3-matplotlib): the Python tests are skipped")
  else()
    set(python_environment PYTHONPATH=${PROJECT_BINARY_DIR}/python PYTHONDONTWRITEBYTECODE=1
        APFIELD_EXECUTABLE=$<TARGET_FILE:apfield> APFIELD_FIGURES_DIR=${PROJECT_SOURCE_DIR}/figures
        MPLBACKEND=Agg MPLCONFIGDIR=${CMAKE_CURRENT_BINARY_DIR}/python/matplotlib)
    file(GLOB python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/python/test_*.py)
    foreach(test_file IN LISTS python_tests)
      get_filename_component(name ${test_file} NAME_WE)
      string(REGEX REPLACE "^test_" "" name ${name})
      add_test(NAME python.${name}
               COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${test_file})
      set_tests_properties(python.${name} PROPERTIES ENVIRONMENT "${python_environment}")
    endforeach()
    set(python_examples_dir ${CMAKE_CURRENT_BINARY_DIR}/python/examples)
    add_test(NAME python.example_basin_map
             COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/python/basin_map.py
                     ${PROJECT_SOURCE_DIR}/figures/basin_two_discs_unicycle.yaml
                     ${python_examples_dir}/basin_map.png)
    add_test(NAME python.example_sweep_beta
             COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/python/sweep_beta.py
                     ${PROJECT_SOURCE_DIR}/figures/fig07_unicycle_beta20_trajectory.yaml
                     ${python_examples_dir}/sweep_beta.png)
    set_tests_properties(python.example_basin_map python.example_sweep_beta PROPERTIES
                         ENVIRONMENT "${python_environment}")
  endif()
endif()

apfield_add_test(compare_tests compare/baseline_update_test.cpp compare/folder_compare_test.cpp
  compare/folder_report_test.cpp compare/folder_summary_test.cpp compare/image_compare_test.cpp
  compare/png_folders.cpp
  LIBRARIES apfield::compare apfield::png apfield::zlib nlohmann_json::nlohmann_json)
target_include_directories(compare_tests PRIVATE ${PROJECT_SOURCE_DIR}/src/compare)
target_compile_definitions(compare_tests PRIVATE
  APFIELD_SNAPSHOTS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/snapshots")

# The composite action's compare step (.github/actions/compare/compare.sh), run as GitHub runs it
# with a fake job summary: exit codes, summary, outputs and report.
add_test(NAME compare_action
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/compare/compare_action_test.sh
                 $<TARGET_FILE:apfield> ${CMAKE_CURRENT_SOURCE_DIR}/snapshots
                 ${CMAKE_CURRENT_BINARY_DIR}/compare-action)

add_subdirectory(fuzz)

# Snapshot tests: every figure in figures/ against its golden in tests/snapshots/, the trajectory
# (simulation layer) and the PNG (drawing layer) checked separately. Rendering is deterministic on
# one machine; the tolerance allows only the last-bit compositing differences another CPU's
# pixman code paths can make (RMS 0.5 of 255, no pixel beyond pixelmatch's threshold), while a
# moved marker or a changed label fails. Each comparison leaves expected, actual and diff images
# in ${APFIELD_SNAPSHOT_RESULTS}/NAME/, and index.html there lists every comparison.
# Passing comparisons keep their images too (about 1 MB a figure), so that a reviewer can see what
# was accepted, not only what failed.
option(APFIELD_SNAPSHOT_KEEP "Keep actual and diff images of passing snapshot tests too" ON)
set(APFIELD_SNAPSHOT_RESULTS "${PROJECT_BINARY_DIR}/snapshot-results" CACHE PATH
    "Where snapshot tests write their results")
set(APFIELD_SNAPSHOT_TOLERANCE 0.5 CACHE STRING "Largest RMS difference a snapshot may show")
set(APFIELD_SNAPSHOT_MAX_DIFF_PIXELS 0 CACHE STRING "Differing pixels a snapshot may show")
file(GLOB snapshot_scenarios CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/figures/*.yaml)
# The goldens are drawn by GCC's build. Clang's kernel (the sanitize build) calls the scalar libm
# where GCC's calls libmvec (src/CMakeLists.txt), different in the last bits, and on the two basin
# maps over occupancy maps a few dozen of the 40,000 starts creep onto a saddle, where those bits
# decide between "stalled" and "not reached in time" (30 of them on map_tb3_basin). Under another
# compiler those two figures may differ in up to 0.2 % of their pixels; every other golden, and
# these two under GCC, must match as before.
set(separatrix_figures "")
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set(separatrix_figures map_tb3_basin map_depot_basin)
endif()
add_test(NAME snapshot_results_clean
         COMMAND ${CMAKE_COMMAND} -E rm -rf ${APFIELD_SNAPSHOT_RESULTS})
set_tests_properties(snapshot_results_clean PROPERTIES FIXTURES_SETUP snapshots)
foreach(scenario IN LISTS snapshot_scenarios)
  get_filename_component(name ${scenario} NAME_WE)
  set(tolerance ${APFIELD_SNAPSHOT_TOLERANCE})
  set(max_diff_pixels ${APFIELD_SNAPSHOT_MAX_DIFF_PIXELS})
  if(name IN_LIST separatrix_figures)
    set(tolerance 8)          # RMS of 0.2 % of the pixels changed fully
    set(max_diff_pixels 1300)  # 0.2 % of the 800 x 800 page
  endif()
  add_test(NAME snapshot_${name}
           COMMAND ${CMAKE_COMMAND} -DAPFIELD=$<TARGET_FILE:apfield> -DSCENARIO=${scenario}
                   -DNAME=${name} -DSNAPSHOTS=${CMAKE_CURRENT_SOURCE_DIR}/snapshots
                   -DRESULTS=${APFIELD_SNAPSHOT_RESULTS}/${name}
                   -DTOLERANCE=${tolerance}
                   -DMAX_DIFF_PIXELS=${max_diff_pixels}
                   -DKEEP=${APFIELD_SNAPSHOT_KEEP}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/snapshots/check_snapshot.cmake)
  set_tests_properties(snapshot_${name} PROPERTIES FIXTURES_REQUIRED snapshots)
endforeach()
# The guard itself: Figure 3's scenario (the integrator) checked against Figure 5's golden and
# trajectory (the unicycle) must fail, naming both layers.
add_test(NAME snapshot_guard_catches_a_changed_figure
         COMMAND ${CMAKE_COMMAND} -DAPFIELD=$<TARGET_FILE:apfield>
                 -DSCENARIO=${PROJECT_SOURCE_DIR}/figures/fig03_integrator_trajectory.yaml
                 -DNAME=fig05_unicycle_trajectory -DSNAPSHOTS=${CMAKE_CURRENT_SOURCE_DIR}/snapshots
                 -DRESULTS=${PROJECT_BINARY_DIR}/snapshot-guard -DTOLERANCE=0.5
                 -DMAX_DIFF_PIXELS=0 -DKEEP=OFF
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/snapshots/check_snapshot.cmake)
set_tests_properties(snapshot_guard_catches_a_changed_figure PROPERTIES
  PASS_REGULAR_EXPRESSION "simulation[ \n]+changed.*drawing[ \n]+differs.*FAIL[ \n]+rms=[0-9]")

add_test(NAME snapshot_report
         COMMAND ${CMAKE_COMMAND} -DRESULTS=${APFIELD_SNAPSHOT_RESULTS}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/snapshots/snapshot_report.cmake)
set_tests_properties(snapshot_report PROPERTIES FIXTURES_CLEANUP snapshots)

# Checks by the tools a reader's software would use: SVG that parses as XML, PDF with every font
# embedded as TrueType (no Type 3 bitmaps).
set(rendered_dir ${CMAKE_CURRENT_BINARY_DIR}/rendered)
add_test(NAME make_rendered_dir COMMAND ${CMAKE_COMMAND} -E make_directory ${rendered_dir})
add_test(NAME render_fig07_all_formats
         COMMAND apfield render ${PROJECT_SOURCE_DIR}/figures/fig07_unicycle_beta20_trajectory.yaml
                 --out ${rendered_dir} --format png,svg,pdf)
set_tests_properties(make_rendered_dir PROPERTIES FIXTURES_SETUP rendered_dir)
set_tests_properties(render_fig07_all_formats PROPERTIES FIXTURES_REQUIRED rendered_dir
                                                         FIXTURES_SETUP rendered_fig07)
find_program(XMLLINT xmllint)
find_program(PDFFONTS pdffonts)
find_program(PDFINFO pdfinfo)
find_program(PDFTOTEXT pdftotext)
if(PDFINFO AND PDFTOTEXT)
  # render2d_tests read report.pdf's page sizes and captions back with poppler.
  target_compile_definitions(render2d_tests PRIVATE APFIELD_PDFINFO="${PDFINFO}"
                                                    APFIELD_PDFTOTEXT="${PDFTOTEXT}")
endif()
if(XMLLINT)
  # render2d_tests parse the SVG of figures that no scenario file draws (yet) with it too.
  target_compile_definitions(render2d_tests PRIVATE APFIELD_XMLLINT="${XMLLINT}")
  # compare_tests parse the folder comparison's JUnit XML with it.
  target_compile_definitions(compare_tests PRIVATE APFIELD_XMLLINT="${XMLLINT}")
endif()
if(XMLLINT AND PDFFONTS)
  add_test(NAME svg_parses_as_xml
           COMMAND ${XMLLINT} --noout ${rendered_dir}/fig07_unicycle_beta20_trajectory.svg)
  add_test(NAME pdf_fonts_are_embedded_truetype
           COMMAND ${CMAKE_COMMAND} -DPDFFONTS=${PDFFONTS}
                   -DPDF=${rendered_dir}/fig07_unicycle_beta20_trajectory.pdf
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/render2d/check_pdf_fonts.cmake)
  set_tests_properties(svg_parses_as_xml pdf_fonts_are_embedded_truetype
                       PROPERTIES FIXTURES_REQUIRED rendered_fig07)
else()
  message(WARNING "xmllint or pdffonts not found (scripts/setup installs them): SVG and PDF checks skipped")
endif()
if(PDFTOTEXT)
  add_test(NAME pdf_text_is_selectable
           COMMAND ${CMAKE_COMMAND} -DPDFTOTEXT=${PDFTOTEXT}
                   -DPDF=${rendered_dir}/fig07_unicycle_beta20_trajectory.pdf
                   "-DTEXTS=Unicycle, β = 20α|x [m]|y [m]|trajectory"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/render2d/check_pdf_text.cmake)
  set_tests_properties(pdf_text_is_selectable PROPERTIES FIXTURES_REQUIRED rendered_fig07)
else()
  message(WARNING "pdftotext not found (scripts/setup installs it): the PDF text check is skipped")
endif()

# The SVGs of figures of every kind against their PNGs: labels kept as <text>, no glyph outlines,
# and, rasterised by librsvg, close to Cairo's PNG. The metric: matplotlib's RMS over RGB (0-255)
# and the fraction of pixels further apart than pixelmatch's threshold 0.1 (anti-aliasing not
# counted). What differs is the edge of glyphs, which Pango (in librsvg) hints and Cairo does not:
# RMS 6-8, under 0.5 % of the pixels. A basin map differs more: librsvg 2.54 ignores
# image-rendering and smooths the cells' edges (browsers and Inkscape keep them crisp), and its
# outcome colours, dark and light side by side for colour-blind readers, make those edges RMS 10.8.
# Each entry: figure|RMS|differing fraction|labels the SVG must hold as <text>...
if(XMLLINT AND RSVG_CONVERT)
  set(svg_figures
    "fig06_unicycle_beta20_field|8|0.005|Unicycle, β = 20α: initial pose and gradient field|x [m]|y [m]|10|point obstacle|−∇U (direction)"
    "fig10_unicycle_two_discs_trajectory|8|0.005|K₁ = 1, K₂ = 10|trajectory|robot pose|obstacle"
    "sweep_q3_4_beta_ratio|8|0.005|(a)  trajectories|(b)  final distance to the goal against β|final distance to the goal [m]|goal tolerance (0.1 m)"
    "basin_two_discs_unicycle|12|0.015|reached · 17.1 %|oscillating · 31.4 %|collided · 0.6 %")
  foreach(entry IN LISTS svg_figures)
    string(REPLACE "|" ";" parts "${entry}")
    list(POP_FRONT parts name rms ratio)
    string(REPLACE ";" "|" texts "${parts}")
    add_test(NAME svg_text_${name}
             COMMAND ${CMAKE_COMMAND} -DXMLLINT=${XMLLINT} -DRSVG_CONVERT=${RSVG_CONVERT}
                     -DAPFIELD=$<TARGET_FILE:apfield> -DSVG=${rendered_dir}/${name}.svg
                     -DPNG=${rendered_dir}/${name}.png "-DTEXTS=${texts}"
                     -DTOLERANCE=${rms} -DMAX_DIFF_RATIO=${ratio}
                     -DRESULTS=${rendered_dir}/svg-raster
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/render2d/check_svg_figure.cmake)
    add_test(NAME render_${name}_png_svg
             COMMAND apfield render ${PROJECT_SOURCE_DIR}/figures/${name}.yaml
                     --out ${rendered_dir} --format png,svg)
    set_tests_properties(render_${name}_png_svg PROPERTIES FIXTURES_REQUIRED rendered_dir
                                                          FIXTURES_SETUP rendered_${name})
    set_tests_properties(svg_text_${name} PROPERTIES FIXTURES_REQUIRED rendered_${name})
  endforeach()
endif()

# Formatting is part of the build's contract: a diff from .clang-format fails the suite.
find_program(CLANG_FORMAT NAMES clang-format clang-format-14)
if(CLANG_FORMAT)
  file(GLOB_RECURSE formatted_sources CONFIGURE_DEPENDS
    ${PROJECT_SOURCE_DIR}/include/*.h ${PROJECT_SOURCE_DIR}/src/*.h ${PROJECT_SOURCE_DIR}/src/*.cpp
    ${PROJECT_SOURCE_DIR}/tests/*.h ${PROJECT_SOURCE_DIR}/tests/*.cpp
    ${PROJECT_SOURCE_DIR}/bench/*.cpp)
  add_test(NAME clang_format
           COMMAND ${CLANG_FORMAT} --dry-run --Werror ${formatted_sources})
else()
  message(WARNING "clang-format not found: the formatting check is not registered")
endif()
