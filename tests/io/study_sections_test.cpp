#include <cmath>

#include <gtest/gtest.h>

#include "apfield/core/simulation.h"
#include "apfield/figure/sweep_figure.h"
#include "apfield/io/run_output.h"
#include "apfield/io/scenario_file.h"
#include "apfield/io/study_output.h"

namespace apfield {
namespace {

const std::string kScenario = R"(workspace: [0, 10, 0, 10]
goal: [6, 6]
obstacles:
  - {center: [5, 5], radius: 0.2}
robot:
  model: unicycle
  start: {position: [2, 1], speed: 1, heading: 0.785}
)";

Result<ScenarioDocument, Error> parse(const std::string& extra, const SweepRequest& request = {}) {
  return parse_scenario_document(kScenario + extra, "s.yaml", request);
}

double repulsion(const Scenario& scenario) {
  return std::get<InverseRepulsion>(scenario.simulation.field.terms[1]).weight;
}

TEST(SweepSection, ReadsListsAndRangesFirstKeyFastest) {
  const auto document = parse(R"(sweep:
  set:
    potential.repulsive.weight: [1, 5, 20]
    obstacles[0].center: "[3, 3]:[4, 4]:3"
  metric: revolutions
)");
  ASSERT_TRUE(document.ok()) << to_string(document.error());
  const SweepPlan& plan = std::get<SweepPlan>(document.value().study);
  ASSERT_EQ(plan.axes.size(), 2u);
  EXPECT_EQ(plan.axes[0].label, "β");
  EXPECT_EQ(plan.axes[0].positions, (std::vector<double>{1, 5, 20}));
  EXPECT_EQ(plan.axes[1].values, (std::vector<std::string>{"[3, 3]", "[3.5, 3.5]", "[4, 4]"}));
  EXPECT_NEAR(plan.axes[1].positions[2], std::sqrt(2.0), 1e-15);
  EXPECT_EQ(plan.axes[1].position_label, "centre: distance from [3, 3] [m]");
  EXPECT_EQ(plan.metric, Metric::revolutions);
  ASSERT_EQ(plan.runs.size(), 9u);
  EXPECT_EQ(plan.runs[1].label, "β = 5, centre = [3, 3]");
  EXPECT_EQ(repulsion(plan.runs[1].scenario), 5.0);
  EXPECT_EQ(plan.runs[7].scenario.simulation.field.environment.obstacles[0].center, Vec2(4, 4));
  EXPECT_EQ(repulsion(plan.runs[7].scenario), 5.0);
}

TEST(SweepSection, TakesTheCommandLineOverTheFile) {
  const auto document =
      parse("sweep:\n  set: {potential.repulsive.weight: [1, 2]}\n",
            {{"potential.attractive.weight=0.5:2:4", "robot.gains.heading=5,10"}, "path_ratio"});
  ASSERT_TRUE(document.ok()) << to_string(document.error());
  const SweepPlan& plan = std::get<SweepPlan>(document.value().study);
  ASSERT_EQ(plan.axes.size(), 2u);
  EXPECT_EQ(plan.axes[0].values, (std::vector<std::string>{"0.5", "1", "1.5", "2"}));
  EXPECT_EQ(plan.axes[1].label, "K₂");
  EXPECT_EQ(plan.runs.size(), 8u);
  EXPECT_EQ(plan.metric, Metric::path_ratio);
  EXPECT_EQ(std::get<UnicycleRobot>(plan.runs[5].scenario.simulation.robot).heading_gain, 10.0);
}

TEST(SweepSection, CommandLineSweepNeedsNoSection) {
  const auto document = parse("", {{"potential.repulsive.weight=1,5"}, std::nullopt});
  ASSERT_TRUE(document.ok()) << to_string(document.error());
  EXPECT_EQ(std::get<SweepPlan>(document.value().study).runs.size(), 2u);
  EXPECT_EQ(std::get<SweepPlan>(document.value().study).metric, Metric::path_length);
}

/// Each run keeps its own copy of the obstacles, so a sweep's runs times the obstacles each holds
/// is bounded: the file's own, or a list the sweep sets.
TEST(SweepSection, RefusesMoreObstaclesInAllThanTheLimit) {
  std::string discs;
  for (int i = 0; i < 11; ++i) {
    discs += (discs.empty() ? "" : ", ") + std::string("{center: [") + std::to_string(i % 10) +
             ", 9], radius: 0}";
  }
  const std::string runs =
      "    potential.attractive.weight: \"1:2:1000\"\n"
      "    potential.repulsive.weight: \"1:2:100\"\n";
  const auto swept = parse("sweep:\n  set:\n    obstacles: [[" + discs + "]]\n" + runs);
  ASSERT_FALSE(swept.ok());
  EXPECT_EQ(to_string(swept.error()),
            "s.yaml:12:33: sweep.set.potential.repulsive.weight: the sweep's 100000 runs would "
            "hold more than 1000000 obstacles in all (a polygon counting its vertices), the "
            "limit (each run keeps its own copy of them)");
  const std::string own = "workspace: [0, 10, 0, 10]\ngoal: [6, 6]\nobstacles: [" + discs +
                          "]\nrobot: {model: integrator, start: {position: [2, 1]}}\n";
  const auto file = parse_scenario_document(own + "sweep:\n  set:\n" + runs, "o.yaml");
  ASSERT_FALSE(file.ok());
  EXPECT_NE(file.error().message.find("more than 1000000 obstacles in all"), std::string::npos)
      << file.error().message;
  const auto within = parse_scenario_document(
      own + "sweep:\n  set:\n    potential.repulsive.weight: \"1:2:1000\"\n", "o.yaml");
  EXPECT_TRUE(within.ok()) << to_string(within.error());
}

/// A polygon costs a run its vertices: 2,000 runs of one 1,000-vertex polygon are over the limit,
/// though they hold 2,000 obstacles.
TEST(SweepSection, CountsAPolygonByItsVertices) {
  std::string vertices;
  for (int k = 0; k < 1000; ++k) {
    const double angle = 6.283185307179586 * k / 1000;
    vertices += (k == 0 ? "[" : ", [") + std::to_string(8 + std::cos(angle)) + ", " +
                std::to_string(8 + std::sin(angle)) + "]";
  }
  const std::string own = "workspace: [0, 10, 0, 10]\ngoal: [6, 6]\nobstacles: [{polygon: [" +
                          vertices + "]}]\nrobot: {model: integrator, start: {position: [2, 1]}}\n";
  const std::string runs =
      "sweep:\n  set:\n    potential.attractive.weight: \"1:2:1000\"\n"
      "    potential.repulsive.weight: [1, 2]\n";
  const auto swept = parse_scenario_document(own + runs, "o.yaml");
  ASSERT_FALSE(swept.ok());
  EXPECT_NE(swept.error().message.find("the sweep's 2000 runs would hold more than 1000000"),
            std::string::npos)
      << swept.error().message;
}

struct BadSweep {
  const char* name;
  std::string extra;
  SweepRequest request;
  std::string where;  ///< expected start of the error: "s.yaml:LINE" or "--set ..."
  std::string says;   ///< a phrase the message must contain
};

/// Names the case in test output; without it GoogleTest prints the struct's bytes, pointers
/// included, and the test's name changes from run to run.
void PrintTo(const BadSweep& c, std::ostream* os) { *os << c.name; }

class SweepErrors : public ::testing::TestWithParam<BadSweep> {};

TEST_P(SweepErrors, NameWhereAndWhat) {
  const BadSweep& c = GetParam();
  const auto document = parse(c.extra, c.request);
  ASSERT_FALSE(document.ok());
  const std::string message = to_string(document.error());
  EXPECT_EQ(message.rfind(c.where, 0), 0u) << message;
  EXPECT_NE(message.find(c.says), std::string::npos) << message;
}

INSTANTIATE_TEST_SUITE_P(
    Cases, SweepErrors,
    ::testing::Values(
        BadSweep{"unknown_path",
                 "",
                 {{"potential.repulsive.wieght=1,2"}, {}},
                 "--set potential.repulsive.wieght=1,2",
                 "did you mean 'weight'"},
        BadSweep{"impossible_value",
                 "",
                 {{"potential.repulsive.weight=1,-5"}, {}},
                 "--set potential.repulsive.weight=1,-5",
                 "must be >= 0"},
        BadSweep{"index_past_end",
                 "",
                 {{"obstacles[3].radius=1,2"}, {}},
                 "--set obstacles[3].radius=1,2",
                 "past the end"},
        BadSweep{"no_equals",
                 "",
                 {{"potential.repulsive.weight"}, {}},
                 "--set potential.repulsive.weight",
                 "PATH=VALUES"},
        BadSweep{"bad_range",
                 "",
                 {{"potential.repulsive.weight=1:2"}, {}},
                 "--set potential.repulsive.weight=1:2",
                 "FROM:TO:COUNT"},
        BadSweep{"range_count",
                 "",
                 {{"potential.repulsive.weight=1:2:1"}, {}},
                 "--set potential.repulsive.weight=1:2:1",
                 "from 2 to 1000"},
        BadSweep{"range_shapes",
                 "",
                 {{"obstacles[0].center=[1,1]:2:3"}, {}},
                 "--set obstacles[0].center=[1,1]:2:3",
                 "different shapes"},
        BadSweep{"figure_key",
                 "",
                 {{"figure.dpi=100,200"}, {}},
                 "--set figure.dpi=100,200",
                 "not part of the scenario"},
        BadSweep{"twice",
                 "",
                 {{"simulation.dt=0.01,0.02", "simulation.dt=0.1,0.2"}, {}},
                 "--set simulation.dt=0.1,0.2",
                 "swept twice"},
        BadSweep{"too_many_runs",
                 "",
                 {{"simulation.dt=0.001:0.01:1000", "potential.attractive.weight=1:2:1000"}, {}},
                 "--set potential.attractive.weight=1:2:1000",
                 "limit of 100000"},
        BadSweep{"unknown_metric",
                 "",
                 {{"simulation.dt=0.01,0.02"}, "lenght"},
                 "--metric",
                 "the metrics are"},
        BadSweep{"file_value_not_a_list",
                 "sweep:\n  set: {potential.repulsive.weight: 5}\n",
                 {},
                 "s.yaml:9:",
                 "a list of values or a range"},
        BadSweep{"file_bad_value",
                 "sweep:\n  set: {potential.repulsive.weight: [1, -2]}\n",
                 {},
                 "s.yaml:9:",
                 "must be >= 0"},
        BadSweep{"with_vary",
                 "sweep:\n  set: {potential.repulsive.weight: [1, 2]}\nfigure:\n  vary: {key: "
                 "simulation.dt, values: [0.01, 0.02]}\n",
                 {},
                 "s.yaml:11:",
                 "sweep.set"},
        BadSweep{"goal_inside",
                 "",
                 {{"obstacles[0].center=[6,6],[1,1]"}, {}},
                 "--set obstacles[0].center=[6,6],[1,1]",
                 "inside obstacles[0]"}),
    [](const ::testing::TestParamInfo<BadSweep>& param) { return param.param.name; });

struct SweptParameter {
  const char* name;
  std::string extra;           ///< added to kScenario: the term or controller that has the key
  std::string set;             ///< KEY=VALUES
  std::string label;           ///< the axis' and the legend's name for the key
  std::string position_label;  ///< the plot's x axis
};

void PrintTo(const SweptParameter& c, std::ostream* os) { *os << c.name; }

class SweptParameterLabels : public ::testing::TestWithParam<SweptParameter> {};

/// A swept key is named as the parameter line names what it sets in that scenario.
TEST_P(SweptParameterLabels, NameTheKeyAsTheParameterLineDoes) {
  const SweptParameter& c = GetParam();
  const auto document = parse(c.extra, {{c.set}, std::nullopt});
  ASSERT_TRUE(document.ok()) << to_string(document.error());
  const SweepPlan& plan = std::get<SweepPlan>(document.value().study);
  EXPECT_EQ(plan.axes[0].label, c.label);
  EXPECT_EQ(plan.axes[0].position_label, c.position_label);
  EXPECT_EQ(plan.runs[0].label, c.label + " = " + plan.axes[0].values[0]);
}

const std::string kConic = "potential:\n  attractive: {shape: conic}\n";
const std::string kHybrid = "potential:\n  attractive: {shape: hybrid, threshold: 1}\n";
const std::string kNavigation =
    "potential:\n  attractive: {shape: navigation_function, bound: {center: [5, 5], radius: 7}}\n";
const std::string kKhatib = "potential:\n  repulsive: {shape: khatib, weight: 20, influence: 2}\n";
const std::string kGeCui = "potential:\n  repulsive: {shape: ge_cui, influence: 2}\n";
const std::string kVortex = "potential:\n  vortex: {weight: 1, influence: 1.5}\n";

INSTANTIATE_TEST_SUITE_P(
    EveryTermAndRobot, SweptParameterLabels,
    ::testing::Values(
        SweptParameter{"quadratic", "", "potential.attractive.weight=1,2", "α", "α"},
        SweptParameter{"conic", kConic, "potential.attractive.weight=1,2", "α", "α"},
        SweptParameter{"hybrid", kHybrid, "potential.attractive.weight=1,2", "ζ", "ζ"},
        SweptParameter{"hybrid_threshold", kHybrid, "potential.attractive.threshold=1,2", "d*",
                       "d* [m]"},
        SweptParameter{"navigation_function", kNavigation, "potential.attractive.k=2,4", "k", "k"},
        SweptParameter{"inverse", "", "potential.repulsive.weight=1,2", "β", "β"},
        SweptParameter{"khatib", kKhatib, "potential.repulsive.weight=1,2", "η", "η"},
        SweptParameter{"khatib_influence", kKhatib, "potential.repulsive.influence=1,2", "ρ₀",
                       "ρ₀ [m]"},
        SweptParameter{"ge_cui", kGeCui, "potential.repulsive.weight=1,2", "η", "η"},
        SweptParameter{"ge_cui_influence", kGeCui, "potential.repulsive.influence=1,2", "ρ₀",
                       "ρ₀ [m]"},
        SweptParameter{"ge_cui_exponent", kGeCui, "potential.repulsive.exponent=1,2", "n", "n"},
        SweptParameter{"vortex", kVortex, "potential.vortex.weight=1,2", "vortex η", "vortex η"},
        SweptParameter{"vortex_influence", kVortex, "potential.vortex.influence=1,2", "ρ₀",
                       "ρ₀ [m]"},
        SweptParameter{"speed_gain", "", "robot.gains.speed=1,2", "K₁", "K₁ [1/s]"},
        SweptParameter{"heading_gain", "", "robot.gains.heading=5,10", "K₂", "K₂ [1/s]"},
        SweptParameter{"offset", "  controller: offset_point\n", "robot.offset=0.1,0.2",
                       "offset point ℓ", "offset point ℓ [m]"},
        SweptParameter{"start_speed", "", "robot.start.speed=0,1", "v₀", "v₀ [m/s]"},
        SweptParameter{"start_heading", "", "robot.start.heading=0,1", "θ₀", "θ₀ [rad]"},
        SweptParameter{"dt", "", "simulation.dt=0.01,0.02", "dt", "dt [s]"},
        SweptParameter{"steps", "", "simulation.steps=100,200", "steps", "steps"},
        SweptParameter{"goal_tolerance", "", "simulation.goal_tolerance=0.1,0.2", "goal tolerance",
                       "goal tolerance [m]"},
        SweptParameter{"not_a_parameter", "", "robot.limits.speed=1,2", "robot.limits.speed",
                       "robot.limits.speed"}),
    [](const ::testing::TestParamInfo<SweptParameter>& param) { return param.param.name; });

/// Issue 14: a sweep of a FIRAS weight was labelled β, and its subtitle repeated ρ₀ per value.
TEST(SweepSection, NamesAKhatibWeightEtaOnItsAxisLegendAndSubtitle) {
  const auto document = parse(kKhatib, {{"potential.repulsive.weight=1,5,20"}, std::nullopt});
  ASSERT_TRUE(document.ok()) << to_string(document.error());
  const SweepPlan& plan = std::get<SweepPlan>(document.value().study);
  EXPECT_EQ(plan.axes[0].label, "η");
  EXPECT_EQ(plan.axes[0].position_label, "η");
  std::vector<SimulationResult> results;
  for (const SweepRun& run : plan.runs) results.push_back(simulate(run.scenario.simulation));
  const Figure figure = build_sweep_figure(document.value().figure, plan, results);
  EXPECT_EQ(figure.subtitle,
            "unicycle (K₁ = 1, K₂ = 10) · α = 1 · η ∈ {1, 5, 20} (FIRAS, ρ₀ = 2 m) · dt = 0.01 s "
            "· 299 steps");
  EXPECT_EQ(figure.subtitle.find("β"), std::string::npos);
  ASSERT_EQ(figure.panels.size(), 2u);  // the trajectories, and the metric against η
  std::vector<std::string> legend;
  for (const Layer& layer : figure.panels[0].layers) {
    if (const auto* path = std::get_if<Path>(&layer)) legend.push_back(path->label);
  }
  EXPECT_EQ(legend, (std::vector<std::string>{"η = 1", "η = 5", "η = 20"}));
  EXPECT_EQ(figure.panels[1].x.label, "η");
  EXPECT_EQ(figure.panels[1].title, "path length against η");
}

TEST(BasinSection, ReadsGridHeadingsAndColouring) {
  const auto document = parse("basin: {grid: 50, headings: 8, color: time}\n");
  ASSERT_TRUE(document.ok()) << to_string(document.error());
  const BasinSpec& spec = std::get<BasinSpec>(document.value().study);
  EXPECT_EQ(spec.grid, 50);
  EXPECT_EQ(spec.headings, 8);
  EXPECT_FALSE(spec.heading);
  EXPECT_EQ(document.value().figure.basin_coloring, BasinColoring::time);
}

TEST(BasinSection, RejectsWhatCannotBeMapped) {
  const std::pair<std::string, std::string> cases[] = {
      {"basin: {grid: 1}\n", "at least 2"},
      {"basin: {grid: 10, heading: 1, headings: 4}\n", "not both"},
      {"basin: {grid: 10, colour: time}\n", "did you mean 'color'"},
      {"basin: {grid: 10}\nsweep: {set: {simulation.dt: [0.01, 0.02]}}\n", "not both"},
      {"basin: {grid: 10}\nfigure: {inset: {region: [5, 7, 5, 7]}}\n",
       "figure.inset: is drawn on one run's map"},
      {"sweep: {set: {simulation.dt: [0.01, 0.02]}}\nfigure:\n  annotations: [{text: a, at: [1, "
       "1]}]\n",
       "figure.annotations: is drawn on one run's map"},
  };
  for (const auto& [extra, says] : cases) {
    const auto document = parse(extra);
    ASSERT_FALSE(document.ok()) << extra;
    EXPECT_NE(to_string(document.error()).find(says), std::string::npos)
        << to_string(document.error());
  }
  const auto integrator = parse_scenario_document(
      "workspace: [0, 10, 0, 10]\ngoal: [6, 6]\nobstacles: []\nrobot: {model: integrator, "
      "start: {position: [2, 1]}}\nbasin: {grid: 10, heading: 1}\n",
      "i.yaml");
  ASSERT_FALSE(integrator.ok());
  EXPECT_NE(to_string(integrator.error()).find("only a unicycle"), std::string::npos);
  const auto oblong = parse_scenario_document(
      "workspace: [0, 20, 0, 10]\ngoal: [6, 6]\nobstacles: []\nrobot: {model: integrator, "
      "start: {position: [2, 1]}}\nbasin: {grid: 10}\n",
      "o.yaml");
  ASSERT_FALSE(oblong.ok());
  EXPECT_NE(to_string(oblong.error()).find("square workspace"), std::string::npos);
}

TEST(BasinCsv, WritesTheStartThenTheSummary) {
  RunSummary run{.outcome = Outcome::reached, .outcome_step = 120};
  run.metrics.steps = 299;
  run.metrics.time_to_reach = 1.1;
  run.metrics.least_clearance = 0.25;
  const std::string row = basin_csv_row({0.125, 9.875}, run, 0.01);
  EXPECT_EQ(row, "0.125,9.875," + summary_csv_cells(run, 0.01) + "\n");
  EXPECT_EQ(row.rfind("0.125,9.875,reached,1.2,299,", 0), 0u) << row;
}

}  // namespace
}  // namespace apfield

namespace apfield {
namespace {

const std::string kRemedies = R"(workspace: [0, 10, 0, 10]
goal: [6, 6]
obstacles:
  - {center: [5, 5], radius: 0.2}
robot:
  model: unicycle
  start: {position: [2, 1], speed: 1, heading: 0.785}
  controller: saturated
  limits: {speed: 1, turn_rate: 6, acceleration: 2}
  dead_band: 0.1
)";

TEST(RemedySchema, ReadsPotentialsControllersAndIntegration) {
  const auto scenario = parse_scenario(
      kRemedies +
          "potential:\n  attractive: {shape: hybrid, weight: 2, threshold: 1.5}\n"
          "  repulsive: {shape: ge_cui, weight: 20, influence: 2, exponent: 3}\n"
          "simulation: {integrator: rk4, collision: swept, max_step_fraction: 0.5}\n",
      "r.yaml");
  ASSERT_TRUE(scenario.ok()) << to_string(scenario.error());
  const SimulationInput& input = scenario.value().simulation;
  const auto& hybrid = std::get<HybridAttraction>(input.field.terms[0]);
  EXPECT_EQ(hybrid.threshold, 1.5);
  const auto& ge_cui = std::get<GeCuiRepulsion>(input.field.terms[1]);
  EXPECT_EQ(ge_cui.influence, 2.0);
  EXPECT_EQ(ge_cui.exponent, 3.0);
  const auto& robot = std::get<UnicycleRobot>(input.robot);
  EXPECT_EQ(robot.controller, UnicycleController::saturated);
  EXPECT_EQ(robot.limits.acceleration, 2.0);
  EXPECT_EQ(robot.dead_band, 0.1);
  EXPECT_EQ(input.settings.integrator, Integrator::rk4);
  EXPECT_EQ(input.settings.collision, CollisionCheck::swept);
  EXPECT_EQ(input.settings.max_step_fraction, 0.5);
}

TEST(RemedySchema, ANavigationFunctionIsTheWholePotential) {
  const auto scenario = parse_scenario(
      kRemedies +
          "potential:\n  attractive: {shape: navigation_function, k: 5, bound: {center: "
          "[5, 5], radius: 7}}\n",
      "r.yaml");
  ASSERT_TRUE(scenario.ok()) << to_string(scenario.error());
  ASSERT_EQ(scenario.value().simulation.field.terms.size(), 1u);
  EXPECT_EQ(std::get<NavigationFunction>(scenario.value().simulation.field.terms[0]).k, 5.0);
}

TEST(RemedySchema, RejectsKeysTheShapeOrControllerDoesNotTake) {
  const std::pair<std::string, std::string> cases[] = {
      {"potential:\n  attractive: {shape: quadratic, threshold: 1}\n", "threshold"},
      {"potential:\n  attractive: {shape: hybrid}\n", "missing required key 'threshold'"},
      {"potential:\n  repulsive: {shape: khatib, weight: 1}\n", "missing required key 'influence'"},
      {"potential:\n  repulsive: {shape: khatib, influence: 1, exponent: 2}\n", "exponent"},
      {"potential:\n  attractive: {shape: navigation_function, bound: {center: [5, 5], radius: "
       "2}}\n",
       "inside the bounding disc"},
      {"potential:\n  attractive: {shape: navigation_function, bound: {center: [5, 5], radius: "
       "9}}\n  repulsive: {shape: inverse}\n",
       "holds the obstacles itself"},
      {"simulation: {max_step_fraction: 1.5}\n", "at most 1"},
      {"simulation: {integrator: verlet}\n", "'verlet' is not one of euler, rk4"},
  };
  for (const auto& [extra, says] : cases) {
    const auto scenario = parse_scenario(kRemedies + extra, "r.yaml");
    ASSERT_FALSE(scenario.ok()) << extra;
    EXPECT_NE(to_string(scenario.error()).find(says), std::string::npos)
        << to_string(scenario.error());
  }
  const auto offset_on_saturated = parse_scenario(kRemedies + "  offset: 0.1\n", "r.yaml");
  ASSERT_FALSE(offset_on_saturated.ok());
  EXPECT_NE(to_string(offset_on_saturated.error()).find("only the offset_point controller"),
            std::string::npos);
}

/// Figure 5's scenario over 15 s: the lab's controller circles the goal 4.5 times.
std::string figure5_for_15_s(const std::string& robot_keys) {
  return "workspace: [0, 10, 0, 10]\ngoal: [6, 6]\nobstacles:\n  - {center: [4, 4], radius: 0}\n"
         "robot:\n  model: unicycle\n  start: {position: [2, 1], speed: 1, heading: 0.785}\n" +
         robot_keys + "simulation: {dt: 0.01, steps: 1499}\n";
}

TEST(RemedySchema, TheSaturatedControllerSaturatesByDefault) {
  const auto read_robot = [](const std::string& keys) {
    const auto scenario = parse_scenario(figure5_for_15_s(keys), "r.yaml");
    EXPECT_TRUE(scenario.ok()) << to_string(scenario.error());
    return std::get<UnicycleRobot>(scenario.value().simulation.robot);
  };
  const UnicycleRobot defaults = read_robot("  controller: saturated\n");
  EXPECT_EQ(defaults.limits.speed, kSaturatedSpeedLimit);
  EXPECT_EQ(defaults.dead_band, 0.1);  // the default goal tolerance
  const UnicycleRobot given =
      read_robot("  controller: saturated\n  limits: {speed: 2, turn_rate: 6}\n  dead_band: 0\n");
  EXPECT_EQ(given.limits.speed, 2.0);
  EXPECT_EQ(given.dead_band, 0.0);
  EXPECT_TRUE(std::isinf(read_robot("  controller: lab\n").limits.speed));
  EXPECT_TRUE(std::isinf(read_robot("  controller: offset_point\n").limits.speed));

  const auto run = [](const std::string& controller) {
    return simulate(parse_scenario(figure5_for_15_s("  controller: " + controller + "\n"), "r.yaml")
                        .value()
                        .simulation);
  };
  const SimulationResult lab = run("lab");
  const SimulationResult saturated = run("saturated");
  EXPECT_GT(lab.metrics.revolutions, 4.0);
  EXPECT_EQ(saturated.outcome, Outcome::reached);
  EXPECT_LT(saturated.metrics.path_length, 0.6 * lab.metrics.path_length);
  EXPECT_LT(*saturated.metrics.turn_effort, 0.2 * *lab.metrics.turn_effort);
}

TEST(RemedySchema, TheSaturatedDeadBandFollowsTheGoalTolerance) {
  std::string text = figure5_for_15_s("  controller: saturated\n");
  text.replace(text.find("steps: 1499}"), 12, "steps: 1499, goal_tolerance: 0.25}");
  const auto scenario = parse_scenario(text, "r.yaml");
  ASSERT_TRUE(scenario.ok()) << to_string(scenario.error());
  EXPECT_EQ(std::get<UnicycleRobot>(scenario.value().simulation.robot).dead_band, 0.25);
}

}  // namespace
}  // namespace apfield
