#include "apfield/io/scenario_file.h"

#include <cmath>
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

/// `count` vertices of a convex polygon in flow style, "[x, y], ..." (a circle's, in the
/// workspace away from the start and goal).
std::string many_vertices(int count) {
  std::string text;
  for (int k = 0; k < count; ++k) {
    const double angle = 2.0 * std::numbers::pi * k / count;
    text += (k == 0 ? "[" : ", [") + std::to_string(8 + std::cos(angle)) + ", " +
            std::to_string(8 + std::sin(angle)) + "]";
  }
  return text;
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
                    7, 20, "robot.gains.heading: must be > 0"},
        BadScenario{"polygon_two_vertices",
                    minimal_with(3, "obstacles:\n  - {polygon: [[4, 4], [5, 4]]}"), 4, 15,
                    "obstacles[0].polygon: has 2 vertices; a polygon needs at least 3"},
        BadScenario{"polygon_not_a_list", minimal_with(3, "obstacles:\n  - {polygon: 3}"), 4, 15,
                    "obstacles[0].polygon: expected a list of vertices [[x, y], ...], got '3'"},
        BadScenario{"polygon_vertex_nan",
                    minimal_with(3, "obstacles:\n  - {polygon: [[4, 4], [5, .nan], [5, 5]]}"), 4,
                    28, "obstacles[0].polygon[1][1]: expected a finite number, got .nan"},
        BadScenario{"polygon_repeated_vertex",
                    minimal_with(3, "obstacles:\n  - {polygon: [[4, 4], [5, 4], [5, 4], [5, 5]]}"),
                    4, 15,
                    "obstacles[0].polygon: vertices 1 and 2 are the same point (5, 4); remove one"},
        BadScenario{"polygon_closed_by_hand",
                    minimal_with(3, "obstacles:\n  - {polygon: [[4, 4], [5, 4], [5, 5], [4, 4]]}"),
                    4, 15, "vertices 3 and 0 are the same point (4, 4)"},
        BadScenario{"polygon_crossing",
                    minimal_with(3, "obstacles:\n  - {polygon: [[4, 4], [5, 5], [5, 4], [4, 5]]}"),
                    4, 15, "obstacles[0].polygon: edges 0 and 2 cross at (4.5, 4.5)"},
        BadScenario{"polygon_touching_itself",
                    minimal_with(3,
                                 "obstacles:\n  - {polygon: [[0, 0], [4, 0], [4, 4], [2, 0], "
                                 "[0, 4]]}"),
                    4, 15, "obstacles[0].polygon: edges 0 and 2 cross at (2, 0)"},
        BadScenario{"polygon_folding_back",
                    minimal_with(3, "obstacles:\n  - {polygon: [[4, 4], [6, 4], [5, 4], [5, 5]]}"),
                    4, 15, "edges 0 and 1 fold back along each other at vertex 1 (6, 4)"},
        BadScenario{"polygon_on_a_line",
                    minimal_with(3, "obstacles:\n  - {polygon: [[4, 4], [5, 5], [7, 7]]}"), 4, 15,
                    "obstacles[0].polygon: has no area: its vertices lie on one line"},
        BadScenario{"polygon_too_many_vertices",
                    minimal_with(3, "obstacles:\n  - {polygon: [" + many_vertices(1001) + "]}"), 4,
                    15, "1001 vertices is more than the limit of 1000"},
        BadScenario{"polygon_with_a_radius",
                    minimal_with(3,
                                 "obstacles:\n  - {polygon: [[4, 4], [5, 4], [5, 5]], "
                                 "radius: 1}"),
                    4, 41, "obstacles[0].radius: unknown key"},
        BadScenario{"disc_after_polygon",
                    minimal_with(3,
                                 "obstacles:\n  - {polygon: [[4, 4], [5, 4], [5, 5]]}\n"
                                 "  - {center: [8, 8], radius: 0.5}"),
                    5, 5, "obstacles[1]: a disc after a polygon: list the discs first"},
        BadScenario{"start_in_polygon",
                    minimal_with(3,
                                 "obstacles:\n  - {center: [8, 8], radius: 0.5}\n"
                                 "  - {polygon: [[1, 0], [3, 0], [3, 2], [1, 2]]}"),
                    8, 21, "robot.start.position: (2, 1) is inside obstacles[1] (a polygon)"},
        BadScenario{"robot_radius_negative", minimal_with(5, "  model: integrator\n  radius: -0.1"),
                    6, 11, "robot.radius: must be >= 0, got -0.1"},
        BadScenario{"start_near_polygon",
                    minimal_with(3,
                                 "obstacles:\n  - {center: [8, 8], radius: 0.5}\n"
                                 "  - {polygon: [[2.08, 0], [3, 0], [3, 2], [2.08, 2]]}") +
                        "  radius: 0.105\n",
                    8, 21,
                    "robot.start.position: (2, 1) is 0.08 m from obstacles[1] (a polygon), less "
                    "than the robot's radius 0.105 m"},
        BadScenario{
            "goal_near_disc",
            minimal_with(3, "obstacles:\n  - {center: [6, 6.3], radius: 0.2}") + "  radius: 0.1\n",
            2, 7,
            "goal: (6, 6) is 0.1 m from obstacles[0] (centre (6, 6.3), radius 0.2), less "
            "than the robot's radius 0.1 m"},
        BadScenario{"navigation_function_among_polygons",
                    minimal_with(3, "obstacles:\n  - {polygon: [[4, 4], [5, 4], [5, 5]]}") +
                        "potential:\n  attractive: {shape: navigation_function, bound: {center: "
                        "[5, 5], radius: 7}}\n",
                    9, 23,
                    "potential.attractive.shape: the navigation function is defined among discs "
                    "only, and this scenario has polygons"},
        BadScenario{"navigation_function_bound_and_radius",
                    std::string(kMinimal) + "  radius: 0.5\npotential:\n  attractive: {shape: "
                                            "navigation_function, bound: {center: [5, 5], radius: "
                                            "5.3}}\n",
                    9, 51, "the robot at the goal and at the start must lie inside the bounding"}),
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

TEST(ParseScenario, ReadsPolygonsInEitherOrientationAndTheRobotsRadius) {
  const auto parsed = parse_scenario(R"(workspace: [0, 10, 0, 10]
goal: [6, 6]
obstacles:
  - {center: [8, 2], radius: 0.5}
  - {polygon: [[3, 3], [4, 3], [4, 4], [3, 4]]}
  - {polygon: [[7, 7], [7, 8], [8, 8], [8, 7]]}
  - {polygon: [[0, 5], [2, 5], [2, 6], [1, 6], [1, 8], [0, 8]]}
robot: {model: integrator, radius: 0.105, start: {position: [2, 1]}}
)",
                                     "polygons.yaml");
  ASSERT_TRUE(parsed.ok()) << to_string(parsed.error());
  const Environment& environment = parsed.value().simulation.field.environment;
  ASSERT_EQ(environment.obstacles.size(), 1u);
  ASSERT_EQ(environment.polygons.size(), 3u);
  EXPECT_EQ(environment.polygons[0].vertices[2], Vec2(4, 4));
  EXPECT_EQ(environment.polygons[1].vertices[1], Vec2(7, 8));
  EXPECT_EQ(environment.robot_radius, 0.105);
  EXPECT_EQ(environment.map, nullptr);
}

TEST(ParseScenario, ARobotIsAPointUnlessGivenARadius) {
  const auto parsed = parse_scenario(kMinimal, "minimal.yaml");
  ASSERT_TRUE(parsed.ok()) << to_string(parsed.error());
  EXPECT_EQ(parsed.value().simulation.field.environment.robot_radius, 0.0);
}

/// Scenarios on a 4 x 4-cell map of 1 m cells, written with them: cell (column 1, row 2) is
/// occupied, cell (2, 2) unknown, the rest free.
class ScenarioOnAMap : public testing::TemporaryDirectoryTest {
 protected:
  void SetUp() override {
    TemporaryDirectoryTest::SetUp();
    write_map(dir_ / "maps");
  }

  static void write_map(const std::filesystem::path& folder) {
    std::filesystem::create_directories(folder);
    std::ofstream(folder / "tiny.yaml") << "image: tiny.pgm\nresolution: 1\norigin: [0, 0, 0]\n"
                                           "negate: 0\noccupied_thresh: 0.65\n"
                                           "free_thresh: 0.196\n";
    std::ofstream(folder / "tiny.pgm") << "P2\n4 4\n255\n255 255 255 255\n255 0 205 255\n"
                                          "255 255 255 255\n255 255 255 255\n";
  }

  /// A scenario on the map at `map_file`, its start at `start` and its goal at (0.5, 0.5).
  static std::string on_map(const std::string& map_file, const std::string& start,
                            const std::string& extra = "") {
    return "map: {file: " + map_file + extra + "}\ngoal: [0.5, 0.5]\n" +
           "robot: {model: integrator, start: {position: " + start + "}}\n";
  }

  Result<ScenarioDocument, Error> load(const std::string& text) const {
    std::ofstream(dir_ / "scenario.yaml") << text;
    return load_scenario_document(dir_ / "scenario.yaml");
  }

  /// The error of loading `text` as a file, "FILE:LINE:COLUMN: message" with the folder left out.
  std::string error_of(const std::string& text) const {
    const auto loaded = load(text);
    if (loaded.ok()) return "accepted";
    std::string message = to_string(loaded.error());
    for (std::size_t at; (at = message.find(dir_.string() + "/")) != std::string::npos;) {
      message.erase(at, dir_.string().size() + 1);
    }
    return message;
  }
};

TEST_F(ScenarioOnAMap, TakesTheMapsExtentAsTheWorkspaceAndNeedsNoObstacles) {
  const auto loaded = load(on_map("maps/tiny.yaml", "[3.5, 0.5]"));
  ASSERT_TRUE(loaded.ok()) << to_string(loaded.error());
  const Scenario& scenario = loaded.value().scenario;
  EXPECT_EQ(scenario.workspace.x_min, 0.0);
  EXPECT_EQ(scenario.workspace.x_max, 4.0);
  EXPECT_EQ(scenario.workspace.y_max, 4.0);
  const Environment& environment = scenario.simulation.field.environment;
  EXPECT_TRUE(environment.obstacles.empty());
  ASSERT_NE(environment.map, nullptr);
  EXPECT_EQ(environment.map->unknown, UnknownCells::occupied);
  EXPECT_EQ(cell_at(environment.map->grid, {1, 2}), Cell::occupied);
  EXPECT_EQ(cell_at(environment.map->grid, {2, 2}), Cell::unknown);
  EXPECT_EQ(environment.map->distances.clearance({1.5, 1.5}), 0.5);
  ASSERT_EQ(loaded.value().maps.size(), 1u);
  EXPECT_EQ(loaded.value().maps[0], environment.map);
}

TEST_F(ScenarioOnAMap, AWorkspaceGivenWinsOverTheMaps) {
  const auto loaded = load("workspace: [-1, 5, -1, 5]\n" + on_map("maps/tiny.yaml", "[3.5, 0.5]"));
  ASSERT_TRUE(loaded.ok()) << to_string(loaded.error());
  EXPECT_EQ(loaded.value().scenario.workspace.x_min, -1.0);
}

TEST_F(ScenarioOnAMap, LeadsTheMapsPathFromTheScenarioFilesFolder) {
  const std::filesystem::path nested = dir_ / "scenes" / "deep";
  write_map(nested / "maps");
  std::ofstream(nested / "s.yaml") << on_map("maps/tiny.yaml", "[3.5, 0.5]");
  const auto loaded = load_scenario_document(nested / "s.yaml");
  ASSERT_TRUE(loaded.ok()) << to_string(loaded.error());
  EXPECT_EQ(loaded.value().folder, nested);
  // Text without a file leads its paths from the folder it is given, or the current one.
  const std::string text = on_map("maps/tiny.yaml", "[3.5, 0.5]");
  EXPECT_TRUE(parse_scenario_document(text, "<string>", {}, nested).ok());
  const std::filesystem::path before = std::filesystem::current_path();
  std::filesystem::current_path(nested);
  const bool from_here = parse_scenario_document(text, "<string>").ok();
  std::filesystem::current_path(before);
  EXPECT_TRUE(from_here);
}

TEST_F(ScenarioOnAMap, RefusesAStartInAnObstacleCellOrTooNearOne) {
  EXPECT_EQ(error_of(on_map("maps/tiny.yaml", "[1.5, 2.5]")),
            "scenario.yaml:3:46: robot.start.position: (1.5, 2.5) is in an occupied cell of the "
            "map (column 1, row 2 from the bottom)");
  EXPECT_EQ(error_of(on_map("maps/tiny.yaml", "[2.5, 2.5]")),
            "scenario.yaml:3:46: robot.start.position: (2.5, 2.5) is in an unknown cell of the "
            "map (column 2, row 2 from the bottom), an obstacle unless the scenario says map: "
            "{unknown: free}");
  EXPECT_EQ(error_of(on_map("maps/tiny.yaml", "[2.5, 2.5]", ", unknown: free")), "accepted");
}

TEST_F(ScenarioOnAMap, RefusesAStartBeyondTheMapsEdgeUnlessUnknownSpaceIsFree) {
  const std::string outside =
      "workspace: [-1, 5, -1, 5]\n" + on_map("maps/tiny.yaml", "[4.5, 0.5]");
  EXPECT_EQ(error_of(outside),
            "scenario.yaml:4:46: robot.start.position: (4.5, 0.5) is outside the map, whose cells "
            "cover [0, 4] x [0, 4]: unknown space, an obstacle unless the scenario says map: "
            "{unknown: free}");
  EXPECT_EQ(error_of("workspace: [-1, 5, -1, 5]\n" +
                     on_map("maps/tiny.yaml", "[4.5, 0.5]", ", unknown: free")),
            "accepted");
}

TEST_F(ScenarioOnAMap, MeasuresTheRobotsRadiusFromTheMap) {
  const std::string text =
      "map: {file: maps/tiny.yaml}\ngoal: [0.5, 0.5]\n"
      "robot: {model: integrator, radius: 0.6, start: {position: [0.5, 2.5]}}\n";
  EXPECT_EQ(error_of(text),
            "scenario.yaml:3:59: robot.start.position: (0.5, 2.5) is 0.5 m from the map's "
            "obstacle cell at (1, 2.5), less than the robot's radius 0.6 m");
}

TEST_F(ScenarioOnAMap, NamesTheMapFileInItsErrors) {
  EXPECT_EQ(error_of(on_map("maps/absent.yaml", "[3.5, 0.5]")),
            "scenario.yaml:1:13: map.file: cannot use the map: maps/absent.yaml: no such file");
  std::ofstream(dir_ / "maps" / "flat.yaml") << "image: tiny.pgm\nresolution: 0\n";
  EXPECT_EQ(error_of(on_map("maps/flat.yaml", "[3.5, 0.5]")),
            "scenario.yaml:1:13: map.file: cannot use the map: maps/flat.yaml:2:13: resolution: "
            "must be > 0, got 0");
  std::ofstream(dir_ / "maps" / "strip.yaml") << "image: strip.pgm\nresolution: 1\n"
                                                 "origin: [0, 0, 0]\nnegate: 0\n"
                                                 "occupied_thresh: 0.65\nfree_thresh: 0.196\n";
  std::ofstream(dir_ / "maps" / "strip.pgm") << "P5\n40000 1\n255\n" << std::string(40000, '\xff');
  EXPECT_EQ(error_of(on_map("maps/strip.yaml", "[3.5, 0.5]")),
            "scenario.yaml:1:13: map.file: cannot use the map: maps/strip.pgm: is 40000 x 1 "
            "pixels, more than the limit of 32767 cells a side (the distance to its obstacles is "
            "computed in 32-bit integers)");
  EXPECT_EQ(error_of(on_map("maps/tiny.yaml", "[3.5, 0.5]", ", unknown: maybe")),
            "scenario.yaml:1:38: map.unknown: 'maybe' is not one of occupied, free");
  EXPECT_EQ(error_of("map: {unknown: free}\n"),
            "scenario.yaml:1:6: map: missing required key 'file'");
}

TEST_F(ScenarioOnAMap, TheNavigationFunctionRefusesAMap) {
  EXPECT_EQ(error_of(on_map("maps/tiny.yaml", "[3.5, 0.5]") +
                     "potential:\n  attractive: {shape: navigation_function, bound: {center: [2, "
                     "2], radius: 3}}\n"),
            "scenario.yaml:5:23: potential.attractive.shape: the navigation function is defined "
            "among discs only, and this scenario has a map");
}

TEST_F(ScenarioOnAMap, WithoutAMapTheWorkspaceAndObstaclesAreRequired) {
  EXPECT_EQ(error_of("goal: [0.5, 0.5]\nrobot: {model: integrator, start: {position: [1, 1]}}\n"),
            "scenario.yaml:1:1: scenario: missing required key 'workspace'");
  EXPECT_EQ(error_of("workspace: [0, 4, 0, 4]\ngoal: [0.5, 0.5]\n"
                     "robot: {model: integrator, start: {position: [1, 1]}}\n"),
            "scenario.yaml:1:1: scenario: missing required key 'obstacles'");
}

/// A sweep reads its document once per run; the runs share the map read once.
TEST_F(ScenarioOnAMap, ASweepsRunsShareOneMap) {
  const auto loaded = load(on_map("maps/tiny.yaml", "[3.5, 0.5]") +
                           "sweep: {set: {robot.start.position: [[3.5, 0.5], [3.5, 1.5]]}}\n");
  ASSERT_TRUE(loaded.ok()) << to_string(loaded.error());
  const auto& plan = std::get<SweepPlan>(loaded.value().study);
  ASSERT_EQ(plan.runs.size(), 2u);
  EXPECT_EQ(plan.runs[1].scenario.simulation.field.environment.map,
            loaded.value().scenario.simulation.field.environment.map);
  EXPECT_EQ(loaded.value().maps.size(), 1u);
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
