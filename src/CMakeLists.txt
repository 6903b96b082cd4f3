configure_file(version.h.in ${PROJECT_BINARY_DIR}/generated/apfield/version.h @ONLY)

# The simulation core: Eigen and the standard library only.
add_library(apfield_core
  core/obstacle.cpp
  core/outcome.cpp
  core/potential.cpp
  core/robot.cpp
  core/scenario.cpp
  core/simulation.cpp
  core/trajectory.cpp)
add_library(apfield::core ALIAS apfield_core)
target_compile_features(apfield_core PUBLIC cxx_std_20)
target_include_directories(apfield_core PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/generated>)
target_link_libraries(apfield_core
  PUBLIC Eigen3::Eigen
  PRIVATE apfield::warnings apfield::determinism)

# Scenario files in (YAML), trajectories and metrics out (CSV, JSON).
add_library(apfield_scenario
  scenario/atomic_file.cpp
  scenario/input_error.cpp
  scenario/number_format.cpp
  scenario/run_output.cpp
  scenario/scenario_file.cpp
  scenario/yaml_reader.cpp)
add_library(apfield::scenario ALIAS apfield_scenario)
target_link_libraries(apfield_scenario
  PUBLIC apfield::core
  PRIVATE yaml-cpp nlohmann_json::nlohmann_json apfield::warnings apfield::determinism)

add_executable(apfield
  cli/main.cpp
  cli/simulate_command.cpp)
target_link_libraries(apfield PRIVATE apfield::scenario CLI11::CLI11 apfield::warnings)
