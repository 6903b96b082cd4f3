// libFuzzer target: any bytes as a scenario file, read as `apfield` reads one (size limit, UTF-8,
// YAML, the schema, the figure, sweep and basin sections), then every scenario it yields simulated
// for a few steps. Besides a crash, a sanitizer finding or a leak, it is a bug when an error lacks
// its file or its sentence, or when a scenario the reader accepts breaks a documented limit.
//
// Lines at the start of the input that begin with "--set " or "--metric " are taken as the
// command line's sweep options, so that their syntax is fuzzed too; the rest is the file. Its map
// paths lead from the working directory, tests/fuzz, whose maps/ the seeds use.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "figure_section.h"
#include "polygon_shape.h"

#include "apfield/core/obstacle.h"
#include "apfield/core/overloaded.h"
#include "apfield/core/potential.h"
#include "apfield/core/simulation.h"
#include "apfield/io/occupancy_map.h"
#include "apfield/io/scenario_file.h"

namespace {

using namespace apfield;

/// Steps each accepted scenario is simulated for: enough to reach the controllers, integrators,
/// escapes and outcome rules, few enough to keep thousands of inputs a second.
constexpr int kStepsSimulated = 32;

/// Sweep runs simulated per input; the rest are only checked.
constexpr std::size_t kSweepRunsSimulated = 4;

constexpr std::string_view kFileName = "fuzz.yaml";

[[noreturn]] void fail(const std::string& what) {
  std::fprintf(stderr, "scenario_reader_fuzzer: %s\n", what.c_str());
  std::abort();
}

void expect(bool holds, const std::string& what) {
  if (!holds) fail(what);
}

bool finite(const Vec2& p) { return std::isfinite(p.x()) && std::isfinite(p.y()); }

void check_free(const Scenario& scenario, const Vec2& p, const std::string& what) {
  expect(finite(p) && contains(scenario.workspace, p), what + " is outside the workspace");
  expect(!touches_any(scenario.simulation.field.environment, p),
         what + " is inside an obstacle or nearer one than the robot's radius");
}

/// The polygons are simple and the map within the limits, as docs/scenarios.md says.
void check_shapes(const Environment& environment) {
  for (const Polygon& polygon : environment.polygons) {
    expect(polygon.vertices.size() <= detail::kMaxPolygonVertices &&
               std::all_of(polygon.vertices.begin(), polygon.vertices.end(), finite) &&
               !detail::polygon_problem(polygon.vertices),
           "a polygon is not simple, not finite or has too many vertices");
  }
  expect(environment.obstacles.size() + environment.polygons.size() <= kMaxObstacles,
         "more obstacles than kMaxObstacles");
  expect(std::isfinite(environment.robot_radius) && environment.robot_radius >= 0.0,
         "the robot's radius is not a finite number >= 0");
  if (!environment.map) return;
  const OccupancyGrid& grid = environment.map->grid;
  expect(grid.width >= 1 && grid.width <= kMaxDistanceTransformSide && grid.height >= 1 &&
             grid.height <= kMaxDistanceTransformSide &&
             grid.cells.size() ==
                 static_cast<std::size_t>(grid.width) * static_cast<std::size_t>(grid.height) &&
             grid.cells.size() <= kMaxMapCells && grid.resolution > 0.0,
         "the map is empty, too large or has no resolution");
}

/// What docs/scenarios.md's schema tables promise of every scenario the reader accepts.
void check_scenario(const Scenario& scenario) {
  const Workspace& w = scenario.workspace;
  expect(std::isfinite(w.x_min) && std::isfinite(w.x_max) && std::isfinite(w.y_min) &&
             std::isfinite(w.y_max) && w.x_min < w.x_max && w.y_min < w.y_max,
         "the workspace is empty or not finite");
  const auto& obstacles = scenario.simulation.field.environment.obstacles;
  check_shapes(scenario.simulation.field.environment);
  for (const Disc& disc : obstacles) {
    expect(finite(disc.center) && std::isfinite(disc.radius) && disc.radius >= 0.0,
           "an obstacle is not a finite disc");
  }
  check_free(scenario, scenario.simulation.field.environment.goal, "the goal");
  check_free(scenario, scenario.simulation.start.position, "the start");
  const SimulationSettings& settings = scenario.simulation.settings;
  expect(settings.dt > 0.0 && settings.dt <= kMaxTimeStep, "dt is outside (0, kMaxTimeStep]");
  expect(settings.steps >= 1 && settings.steps <= kMaxSteps, "steps is outside [1, kMaxSteps]");
  expect(settings.goal_tolerance > 0.0 && std::isfinite(settings.goal_tolerance),
         "goal_tolerance is not a positive number");
}

void simulate_briefly(const Scenario& scenario) {
  SimulationInput input = scenario.simulation;
  input.settings.steps = std::min(input.settings.steps, kStepsSimulated);
  const SimulationResult result = simulate(input);
  expect(result.metrics.steps <= input.settings.steps, "the run took more steps than it may");
  expect(result.trajectory.states.size() == static_cast<std::size_t>(result.metrics.steps) + 1,
         "the run does not keep one state per step and the start");
}

void check_figure(const FigureSpec& figure, std::size_t runs) {
  const FigurePage page = figure_page(figure, PageShape::square);
  expect(page.width_px() >= 36 && page.width_px() <= 10'000 && page.height_px() >= 36 &&
             page.height_px() <= 10'000,
         "the figure's raster is outside 36 to 10,000 px");
  expect(figure.raster_dpi() >= 36.0 && figure.raster_dpi() <= 1200.0,
         "dpi is outside 36 to 1,200");
  expect(figure.contour_levels >= 1 && figure.contour_levels <= 50, "contours is outside 1 to 50");
  expect(!figure.formats.empty(), "the figure has no formats");
  expect(runs >= 1 && runs <= detail::kMaxVariations, "figure.vary gives too many or no runs");
}

void check_runs(const FigureSpec& figure, const std::vector<ScenarioRun>& runs) {
  check_figure(figure, runs.size());
  for (const ScenarioRun& run : runs) {
    check_scenario(run.scenario);
    simulate_briefly(run.scenario);
  }
}

void check_sweep(const SweepPlan& plan) {
  std::size_t grid = 1;
  for (const SweepAxis& axis : plan.axes) {
    expect(!axis.values.empty() && axis.values.size() <= kMaxSweepValues,
           "a swept key has no values or more than kMaxSweepValues");
    expect(axis.positions.size() == axis.values.size(), "a value has no place on the plot");
    grid *= axis.values.size();
  }
  expect(!plan.axes.empty() && plan.runs.size() == grid && grid <= kMaxSweepRuns,
         "the sweep's runs are not its grid of values, within kMaxSweepRuns");
  std::size_t obstacles = 0;
  for (std::size_t i = 0; i < plan.runs.size(); ++i) {
    check_scenario(plan.runs[i].scenario);
    const Environment& environment = plan.runs[i].scenario.simulation.field.environment;
    obstacles += environment.obstacles.size();
    for (const Polygon& polygon : environment.polygons) obstacles += polygon.vertices.size();
    if (i < kSweepRunsSimulated) simulate_briefly(plan.runs[i].scenario);
  }
  expect(obstacles <= kMaxSweepObstacles,
         "the sweep's runs hold more than kMaxSweepObstacles, polygons counted by vertices");
}

void check_basin(const BasinSpec& spec) {
  expect(spec.grid >= 2 && spec.grid <= kMaxBasinGrid, "basin.grid is outside 2 to kMaxBasinGrid");
  expect(spec.headings >= 1 && spec.headings <= kMaxBasinHeadings,
         "basin.headings is outside 1 to kMaxBasinHeadings");
}

void check_document(const ScenarioDocument& document) {
  check_scenario(document.scenario);
  // A sweep or basin map draws the scenario as written too: its figure is checked as one run's.
  const std::vector<ScenarioRun> as_written{{"", document.scenario}};
  std::visit(overloaded{[&](const SingleRun&) { check_runs(document.figure, as_written); },
                        [&](const VariedRuns& varied) { check_runs(document.figure, varied.runs); },
                        [&](const SweepPlan& plan) {
                          check_runs(document.figure, as_written);
                          check_sweep(plan);
                        },
                        [&](const BasinSpec& spec) {
                          check_runs(document.figure, as_written);
                          check_basin(spec);
                        }},
             document.study);
}

/// Takes the leading "--set ..." and "--metric ..." lines off `text`.
SweepRequest take_sweep_options(std::string_view& text) {
  SweepRequest request;
  for (;;) {
    const std::size_t end = std::min(text.find('\n'), text.size());
    const std::string_view line = text.substr(0, end);
    if (line.starts_with("--set ")) {
      request.sets.emplace_back(line.substr(6));
    } else if (line.starts_with("--metric ")) {
      request.metric = std::string(line.substr(9));
    } else {
      return request;
    }
    text.remove_prefix(std::min(end + 1, text.size()));
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string_view text(reinterpret_cast<const char*>(data), size);
  const SweepRequest sweep = take_sweep_options(text);
  const auto document = parse_scenario_document(text, std::string(kFileName), sweep);
  if (document) {
    check_document(document.value());
  } else {
    // An error in a --set or the --metric is reported at the option, which has no place in the
    // file.
    const Error& error = document.error();
    expect(error.kind == ErrorKind::bad_input && error.location.has_value(),
           "an error is no bad input at a location: " + to_string(error));
    const std::string file = error.location ? error.location->file : "";
    const bool at_a_set =
        std::any_of(sweep.sets.begin(), sweep.sets.end(),
                    [&](const std::string& set) { return file == "--set " + set; });
    const bool at_the_metric = sweep.metric && file == "--metric";
    expect(file == kFileName || at_a_set || at_the_metric,
           "an error names neither the file nor an option: " + file);
    expect(!error.message.empty(), "an error has no message");
  }
  return 0;
}
