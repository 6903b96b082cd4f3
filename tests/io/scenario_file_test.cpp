#include "apfield/io/scenario_file.h"

#include <filesystem>
#include <fstream>
#include <numbers>

#include "support/temporary_directory.h"
#include <gtest/gtest.h>

namespace apfield {
namespace {

constexpr const char* kLabUnicycle = R"(title: Unicycle, two disc obstacles
workspace: [0, 10, 0, 10]
goal: [6, 6]
obstacles:
  - {center: [4, 4], radius: 0.2}
  - {center: [6, 4], radius: 0.2}
robot:
  model: unicycle
  start: {position: [2, 1], speed: 1, heading: 0.7853981633974483}
  gains: {speed: 1.5, heading: 8}
potential:
  attractive: {shape: conic, weight: 2}
  repulsive: {shape: inverse, weight: 3}
simulation: {dt: 0.02, steps: 150, goal_tolerance: 0.05, stop_at_goal: true, stall_gradient: 0.01}
)";

constexpr const char* kMinimal = R"(workspace: [0, 10, 0, 10]
goal: [6, 6]
obstacles: []
robot:
  model: integrator
  start: {position: [2, 1]}
)";

TEST(ParseScenario, ReadsEverySection) {
  const auto parsed = parse_scenario(kLabUnicycle, "lab.yaml");
  ASSERT_TRUE(parsed.ok()) << to_string(parsed.error());
  const Scenario& scenario = parsed.value();
  EXPECT_EQ(scenario.title, "Unicycle, two disc obstacles");
  EXPECT_EQ(scenario.workspace.x_max, 10.0);
  const SimulationInput& input = scenario.simulation;
  EXPECT_EQ(input.field.environment.goal, Vec2(6, 6));
  ASSERT_EQ(input.field.environment.obstacles.size(), 2u);
  EXPECT_EQ(input.field.environment.obstacles[1].center, Vec2(6, 4));
  EXPECT_EQ(input.field.environment.obstacles[1].radius, 0.2);
  const auto& robot = std::get<UnicycleRobot>(input.robot);
  EXPECT_EQ(robot.speed_gain, 1.5);
  EXPECT_EQ(robot.heading_gain, 8.0);
  EXPECT_EQ(input.start.position, Vec2(2, 1));
  EXPECT_EQ(input.start.speed, 1.0);
  EXPECT_EQ(input.start.heading, std::numbers::pi / 4);
  ASSERT_EQ(input.field.terms.size(), 2u);
  EXPECT_EQ(std::get<ConicAttraction>(input.field.terms[0]).weight, 2.0);
  EXPECT_EQ(std::get<InverseRepulsion>(input.field.terms[1]).weight, 3.0);
  EXPECT_EQ(input.settings.dt, 0.02);
  EXPECT_EQ(input.settings.steps, 150);
  EXPECT_EQ(input.settings.goal_tolerance, 0.05);
  EXPECT_TRUE(input.settings.stop_at_goal);
  EXPECT_EQ(input.settings.stall_gradient, 0.01);
}

TEST(ParseScenario, FillsInTheLabsDefaults) {
  const auto parsed = parse_scenario(kMinimal, "minimal.yaml");
  ASSERT_TRUE(parsed.ok()) << to_string(parsed.error());
  const SimulationInput& input = parsed.value().simulation;
  EXPECT_TRUE(parsed.value().title.empty());
  EXPECT_TRUE(std::holds_alternative<IntegratorRobot>(input.robot));
  ASSERT_EQ(input.field.terms.size(), 2u);
  EXPECT_EQ(std::get<QuadraticAttraction>(input.field.terms[0]).weight, 1.0);
  EXPECT_EQ(std::get<InverseRepulsion>(input.field.terms[1]).weight, 1.0);
  EXPECT_EQ(input.settings.dt, 0.01);
  EXPECT_EQ(input.settings.steps, 299);
  EXPECT_EQ(input.settings.goal_tolerance, 0.1);
  EXPECT_FALSE(input.settings.stop_at_goal);
}

TEST(ParseScenario, UnicycleGainsDefaultToTheLabs) {
  const auto parsed = parse_scenario(R"(workspace: [0, 10, 0, 10]
goal: [6, 6]
obstacles: []
robot: {model: unicycle, start: {position: [2, 1], speed: 0, heading: 1}}
)",
                                     "u.yaml");
  ASSERT_TRUE(parsed.ok()) << to_string(parsed.error());
  const auto& robot = std::get<UnicycleRobot>(parsed.value().simulation.robot);
  EXPECT_EQ(robot.speed_gain, 1.0);
  EXPECT_EQ(robot.heading_gain, 10.0);
}

struct BadScenario {
  const char* name;
  std::string yaml;
  int line;
  int column;
  const char* message;
};

void PrintTo(const BadScenario& bad, std::ostream* out) { *out << bad.name; }

class ParseScenarioError : public ::testing::TestWithParam<BadScenario> {};

TEST_P(ParseScenarioError, NamesTheFileLineColumnAndProblem) {
  const BadScenario& bad = GetParam();
  const auto parsed = parse_scenario(bad.yaml, "bad.yaml");
  ASSERT_FALSE(parsed.ok()) << "accepted:\n" << bad.yaml;
  const Error& error = parsed.error();
  EXPECT_EQ(error.kind, ErrorKind::bad_input);
  ASSERT_TRUE(error.location) << error.message;
  EXPECT_EQ(error.location->file, "bad.yaml");
  EXPECT_EQ(error.location->line, bad.line) << error.message;
  EXPECT_EQ(error.location->column, bad.column) << error.message;
  EXPECT_NE(error.message.find(bad.message), std::string::npos)
      << "message: " << error.message << "\nexpected to contain: " << bad.message;
}

/// kMinimal with line `line` (1-based) replaced by `replacement`.
std::string minimal_with(int line, const std::string& replacement) {
  std::string text = kMinimal;
  std::size_t begin = 0;
  for (int i = 1; i < line; ++i) begin = text.find('\n', begin) + 1;
  const std::size_t end = text.find('\n', begin);
  return text.replace(begin, end - begin, replacement);
}

/// A unicycle scenario whose robot section ends with the lines `robot_tail`.
std::string unicycle_with(const std::string& robot_tail) {
  return "workspace: [0, 10, 0, 10]\ngoal: [6, 6]\nobstacles: []\nrobot:\n  model: unicycle\n" +
         robot_tail;
}

INSTANTIATE_TEST_SUITE_P(
    Schema, ParseScenarioError,
    ::testing::Values(
        BadScenario{"empty", "", 0, 0, "the file is empty"},
        BadScenario{"not_yaml", "workspace: [0, 10\n", 2, 1, "not valid YAML"},
        BadScenario{"top_level_list", "- 1\n- 2\n", 1, 1, "expected a mapping"},
        BadScenario{"top_level_scalar", "hello\n", 1, 1, "expected a mapping"},
        BadScenario{"unknown_key", std::string(kMinimal) + "figur: {}\n", 7, 1,
                    "figur: unknown key"},
        BadScenario{"unknown_key_suggestion", std::string(kMinimal) + "simulaton: {}\n", 7, 1,
                    "did you mean 'simulation'?"},
        BadScenario{"duplicate_key", std::string(kMinimal) + "goal: [5, 5]\n", 7, 1,
                    "goal: given twice"},
        BadScenario{"missing_workspace", minimal_with(1, ""), 2, 1,
                    "missing required key 'workspace'"},
        BadScenario{"missing_model", minimal_with(5, ""), 6, 3,
                    "robot: missing required key 'model'"},
        BadScenario{"model_typo", minimal_with(5, "  model: unicylce"), 5, 10,
                    "robot.model: 'unicylce' is not one of integrator, unicycle"},
        BadScenario{"workspace_short", minimal_with(1, "workspace: [0, 10, 0]"), 1, 12,
                    "workspace: expected a list of 4 numbers [xmin, xmax, ymin, ymax], got 3"},
        BadScenario{"workspace_inverted", minimal_with(1, "workspace: [10, 0, 0, 10]"), 1, 12,
                    "xmin < xmax"},
        BadScenario{"goal_three", minimal_with(2, "goal: [6, 6, 6]"), 2, 7,
                    "goal: expected a list of 2 numbers [x, y], got 3 items"},
        BadScenario{"goal_text", minimal_with(2, "goal: [6, six]"), 2, 11,
                    "goal[1]: expected a number, got 'six'"},
        BadScenario{"goal_nan", minimal_with(2, "goal: [.nan, 6]"), 2, 8,
                    "goal[0]: expected a finite number, got .nan"},
        BadScenario{"goal_inf", minimal_with(2, "goal: [6, -.inf]"), 2, 11,
                    "expected a finite number"},
        BadScenario{"goal_outside", minimal_with(2, "goal: [12, 6]"), 2, 7,
                    "goal: (12, 6) is outside the workspace [0, 10] x [0, 10]"},
        BadScenario{"goal_in_obstacle",
                    minimal_with(3, "obstacles:\n  - {center: [6, 6.1], radius: 0.2}"), 2, 7,
                    "goal: (6, 6) is inside obstacles[0]"},
        BadScenario{"negative_radius",
                    minimal_with(3, "obstacles:\n  - {center: [4, 4], radius: -1}"), 4, 30,
                    "obstacles[0].radius: must be >= 0, got -1"},
        BadScenario{"missing_radius", minimal_with(3, "obstacles:\n  - {center: [4, 4]}"), 4, 5,
                    "obstacles[0]: missing required key 'radius'"},
        BadScenario{"obstacles_not_list", minimal_with(3, "obstacles: {center: [4, 4]}"), 3, 12,
                    "obstacles: expected a list"},
        BadScenario{"start_in_obstacle",
                    minimal_with(3, "obstacles:\n  - {center: [2, 1], radius: 0.5}"), 7, 21,
                    "robot.start.position: (2, 1) is inside obstacles[0]"},
        BadScenario{"start_outside", minimal_with(6, "  start: {position: [2, -1]}"), 6, 21,
                    "robot.start.position: (2, -1) is outside the workspace"},
        BadScenario{"integrator_speed", minimal_with(6, "  start: {position: [2, 1], speed: 1}"), 6,
                    36, "robot.start.speed: only the unicycle model has a speed"},
        BadScenario{"integrator_gains", std::string(kMinimal) + "  gains: {speed: 1}\n", 7, 10,
                    "robot.gains: only the unicycle model has gains"},
        BadScenario{"unicycle_without_heading",
                    unicycle_with("  start: {position: [2, 1], speed: 1}\n"), 6, 10,
                    "robot.start: missing required key 'heading'"},
        BadScenario{"dt_zero", std::string(kMinimal) + "simulation: {dt: 0}\n", 7, 18,
                    "simulation.dt: must be > 0, got 0"},
        BadScenario{"dt_negative", std::string(kMinimal) + "simulation: {dt: -0.01}\n", 7, 18,
                    "simulation.dt: must be > 0"},
        BadScenario{"steps_over_cap", std::string(kMinimal) + "simulation: {steps: 1000001}\n", 7,
                    21, "1000001 is more than the limit of 1000000"},
        BadScenario{"steps_huge",
                    std::string(kMinimal) + "simulation: {steps: 99999999999999999999}\n", 7, 21,
                    "expected a whole number"},
        BadScenario{"steps_fraction", std::string(kMinimal) + "simulation: {steps: 10.5}\n", 7, 21,
                    "expected a whole number from 1 to 1000000, got '10.5'"},
        BadScenario{"steps_zero", std::string(kMinimal) + "simulation: {steps: 0}\n", 7, 21,
                    "must be at least 1"},
        BadScenario{"stop_at_goal_text",
                    std::string(kMinimal) + "simulation: {stop_at_goal: maybe}\n", 7, 28,
                    "expected true or false"},
        BadScenario{
            "attractive_shape",
            std::string(kMinimal) + "potential:\n  attractive: {shape: conical}\n", 8, 23,
            "'conical' is not one of quadratic, conic, hybrid, navigation_function; did you mean "
            "'conic'?"},
        BadScenario{"repulsive_shape",
                    std::string(kMinimal) + "potential:\n  repulsive: {shape: firas}\n", 8, 22,
                    "'firas' is not one of inverse, khatib, ge_cui"},
        BadScenario{"negative_weight",
                    std::string(kMinimal) + "potential:\n  repulsive: {weight: -20}\n", 8, 23,
                    "potential.repulsive.weight: must be >= 0"},
        BadScenario{"gain_zero",
                    unicycle_with("  start: {position: [2, 1], speed: 1, heading: 0}\n"
                                  "  gains: {heading: 0}\n"),
                    7, 20, "robot.gains.heading: must be > 0"}),
    [](const ::testing::TestParamInfo<BadScenario>& param_info) {
      return std::string(param_info.param.name);
    });

TEST(LoadScenario, NamesAMissingFile) {
  const auto loaded = load_scenario("/nonexistent/scenario.yaml");
  ASSERT_FALSE(loaded.ok());
  EXPECT_EQ(to_string(loaded.error()), "/nonexistent/scenario.yaml: no such file");
}

TEST(LoadScenario, RefusesADirectory) {
  const auto loaded = load_scenario(std::filesystem::temp_directory_path());
  ASSERT_FALSE(loaded.ok());
  EXPECT_NE(loaded.error().message.find("not a regular file"), std::string::npos);
}

/// Scenario files written for the test, each in a folder of its own.
using LoadScenarioFile = testing::TemporaryDirectoryTest;

TEST_F(LoadScenarioFile, RefusesAFileOverTheSizeLimit) {
  const std::filesystem::path path = dir_ / "oversized_scenario.yaml";
  {
    std::ofstream out(path);
    out << kMinimal << "# " << std::string(kMaxScenarioFileBytes, 'x') << "\n";
  }
  const auto loaded = load_scenario(path);
  ASSERT_FALSE(loaded.ok());
  EXPECT_NE(loaded.error().message.find("more than the limit"), std::string::npos);
}

TEST_F(LoadScenarioFile, ReadsAFileAndNamesItInErrors) {
  const std::filesystem::path path = dir_ / "bad_model.yaml";
  {
    std::ofstream out(path);
    out << minimal_with(5, "  model: tank");
  }
  const auto loaded = load_scenario(path);
  ASSERT_FALSE(loaded.ok());
  EXPECT_EQ(to_string(loaded.error()),
            path.string() + ":5:10: robot.model: 'tank' is not one of integrator, unicycle");
}

/// A file whose bytes are not UTF-8 (here UTF-16 with its byte order mark) is refused as such,
/// rather than decoded as something else and reported as nonsense.
TEST_F(LoadScenarioFile, RefusesAFileThatIsNotUtf8) {
  const std::filesystem::path path = dir_ / "utf16_scenario.yaml";
  {
    std::ofstream out(path, std::ios::binary);
    out << std::string("\xff\xfew\0o\0r\0", 8);
  }
  const auto loaded = load_scenario(path);
  ASSERT_FALSE(loaded.ok());
  EXPECT_NE(loaded.error().message.find("not UTF-8 text (byte 1"), std::string::npos)
      << loaded.error().message;
}

/// Text in memory is checked as a file is, so that no caller hands the YAML parser what
/// load_scenario refuses.
TEST(ParseScenario, RefusesTextThatIsNotUtf8OrOverTheSizeLimit) {
  const std::string latin1 = std::string(kMinimal) + "# caf\xe9\n";
  const auto not_utf8 = parse_scenario(latin1, "latin1.yaml");
  ASSERT_FALSE(not_utf8.ok());
  EXPECT_EQ(to_string(not_utf8.error()),
            "latin1.yaml: not UTF-8 text (byte " + std::to_string(latin1.size() - 1) +
                " is not part of a UTF-8 character); save it as UTF-8");
  const auto oversized = parse_scenario(
      std::string(kMinimal) + "# " + std::string(kMaxScenarioFileBytes, 'x') + "\n", "big.yaml");
  ASSERT_FALSE(oversized.ok());
  EXPECT_NE(oversized.error().message.find("more than the limit of 1048576 bytes"),
            std::string::npos)
      << oversized.error().message;
}

TEST(ParseScenario, SurvivesHostileDocuments) {
  const std::pair<std::string, std::string> cases[] = {
      {"[1, 2, 3]\n", "1:1: the file: expected a mapping"},
      {"hello\n", "1:1: the file: expected a mapping"},
      {"workspace: " + std::string(100000, '[') + std::string(100000, ']') + "\n",
       "not valid YAML"},
      // Aliases of aliases: a billion laughs if anything expanded them.
      {"a0: &a0 [x, x, x, x, x, x, x, x, x, x]\na1: &a1 [*a0, *a0, *a0, *a0, *a0, *a0, *a0, *a0]\n"
       "a2: &a2 [*a1, *a1, *a1, *a1, *a1, *a1, *a1, *a1]\nworkspace: *a2\n",
       "unknown key"},
      {std::string(kMinimal) + "simulation: {dt: 1e300}\n", "simulation.dt: must be at most 60 s"},
      {std::string(kMinimal) + "simulation: {steps: 99999999999999999999999}\n",
       "expected a whole number from 1 to 1000000"},
  };
  for (const auto& [yaml, says] : cases) {
    const auto parsed = parse_scenario(yaml, "h.yaml");
    ASSERT_FALSE(parsed.ok()) << yaml.substr(0, 60);
    EXPECT_NE(to_string(parsed.error()).find(says), std::string::npos) << to_string(parsed.error());
  }
}

}  // namespace
}  // namespace apfield
