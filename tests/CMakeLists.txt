find_package(GTest REQUIRED)
include(GoogleTest)

# Fixtures shared by the tests of every layer: the lab's scenarios and trajectory files.
add_library(apfield_test_support STATIC support/lab_fixtures.cpp)
target_include_directories(apfield_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(apfield_test_support PUBLIC apfield::core PRIVATE apfield::warnings)
target_compile_definitions(apfield_test_support PUBLIC
  APFIELD_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  APFIELD_FIGURES_DIR="${PROJECT_SOURCE_DIR}/figures")

# apfield_add_test(NAME source... LIBRARIES lib...): one GoogleTest executable, its cases
# registered with CTest one by one.
function(apfield_add_test name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "LIBRARIES")
  add_executable(${name} ${arg_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE ${arg_LIBRARIES} apfield_test_support GTest::gtest_main
                                        apfield::warnings apfield::determinism)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)
endfunction()

apfield_add_test(core_tests
  core/obstacle_test.cpp
  core/outcome_test.cpp
  core/potential_test.cpp
  core/robot_test.cpp
  core/scenario_test.cpp
  core/simulation_test.cpp
  core/trajectory_test.cpp
  LIBRARIES apfield::core)

apfield_add_test(scenario_tests
  scenario/atomic_file_test.cpp
  scenario/figures_test.cpp
  scenario/input_error_test.cpp
  scenario/run_output_test.cpp
  scenario/scenario_file_test.cpp
  LIBRARIES apfield::scenario nlohmann_json::nlohmann_json)

apfield_add_test(cli_tests cli/cli_test.cpp LIBRARIES apfield::core)
target_compile_definitions(cli_tests PRIVATE APFIELD_EXECUTABLE="$<TARGET_FILE:apfield>")
add_dependencies(cli_tests apfield)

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
