#include "apfield/io/run_output.h"

#include <array>
#include <cassert>
#include <cmath>
#include <sstream>

#include <nlohmann/json.hpp>

#include "apfield/core/critical_points.h"
#include "apfield/core/metric.h"
#include "apfield/core/number_format.h"

namespace apfield {
namespace {

bool is_unicycle(const Scenario& scenario) {
  return std::holds_alternative<UnicycleRobot>(scenario.simulation.robot);
}

/// JSON has no infinity or NaN: such a metric is written as null rather than as a bogus number.
nlohmann::ordered_json finite_or_null(double x) {
  return std::isfinite(x) ? nlohmann::ordered_json(x) : nlohmann::ordered_json(nullptr);
}

nlohmann::ordered_json state_json(const Scenario& scenario, const RobotState& state) {
  nlohmann::ordered_json json{{"x", state.position.x()}, {"y", state.position.y()}};
  if (is_unicycle(scenario)) {
    json["v"] = state.speed;
    json["theta"] = state.heading;
  }
  return json;
}

/// x with `decimals` decimals; a number too large for that to read, or an infinite one (a run that
/// diverged), in scientific notation or as a word.
std::string fixed(double x, int decimals) {
  if (std::isnan(x)) return "undefined";
  if (std::isinf(x)) return x > 0 ? "infinite" : "-infinite";
  std::ostringstream text;
  if (std::abs(x) >= 1e9) {
    text.precision(4);
    text << x;
    return text.str();
  }
  text.setf(std::ios::fixed);
  text.precision(decimals);
  text << x;
  return text.str();
}

std::string point_text(const Vec2& p) {
  return "(" + fixed(p.x(), 4) + ", " + fixed(p.y(), 4) + ")";
}

/// Each obstacle as the summary names it, in the environment's order (discs, polygons, the map),
/// which is the file's.
std::vector<std::string> obstacle_names(const Environment& environment) {
  std::vector<std::string> names;
  for (const Disc& disc : environment.obstacles) {
    names.push_back("obstacles[" + std::to_string(names.size()) + "] at " +
                    point_text(disc.center));
  }
  for (const Polygon& polygon : environment.polygons) {
    names.push_back("obstacles[" + std::to_string(names.size()) + "], a polygon of " +
                    std::to_string(polygon.vertices.size()) + " vertices");
  }
  if (environment.map) names.emplace_back("the map");
  return names;
}

nlohmann::ordered_json critical_points_json(const std::vector<CriticalPoint>& critical_points) {
  nlohmann::ordered_json points = nlohmann::ordered_json::array();
  for (const CriticalPoint& point : critical_points) {
    points.push_back({{"kind", to_string(point.kind)},
                      {"position", {point.position.x(), point.position.y()}},
                      {"potential", point.potential}});
  }
  return points;
}

/// One line per critical point of U, with its distance to the goal: where the robot may really be
/// going.
std::string critical_points_text(const Scenario& scenario,
                                 const std::vector<CriticalPoint>& points) {
  if (points.empty()) return "  no critical point of U in the free workspace\n";
  const Vec2 goal = scenario.simulation.field.environment.goal;
  std::string text = "  critical points of U:\n";
  for (const CriticalPoint& point : points) {
    text += "    " + std::string(to_string(point.kind)) + " at " + point_text(point.position) +
            ", U = " + readable(point.potential) + ", " + fixed((point.position - goal).norm(), 4) +
            " m from the goal\n";
  }
  return text;
}

}  // namespace

std::string trajectory_csv(const Scenario& scenario, const SimulationResult& result) {
  const bool unicycle = is_unicycle(scenario);
  const double dt = scenario.simulation.settings.dt;
  std::string csv = unicycle ? "step,t,x,y,v,theta\n" : "step,t,x,y\n";
  const std::vector<RobotState>& states = result.trajectory.states;
  for (std::size_t k = 0; k < states.size(); ++k) {
    const RobotState& s = states[k];
    csv += std::to_string(k) + ',' + shortest(static_cast<double>(k) * dt) + ',' +
           shortest(s.position.x()) + ',' + shortest(s.position.y());
    if (unicycle) csv += ',' + shortest(s.speed) + ',' + shortest(s.heading);
    csv += '\n';
  }
  return csv;
}

std::string run_json(const Scenario& scenario, const std::string& scenario_file,
                     const SimulationResult& result,
                     const std::vector<CriticalPoint>& critical_points) {
  const RunMetrics& m = result.metrics;
  nlohmann::ordered_json clearances = nlohmann::ordered_json::array();
  for (double c : m.min_clearance) clearances.push_back(finite_or_null(c));
  const nlohmann::ordered_json json{
      {"scenario", scenario_file},
      {"title", scenario.title},
      {"robot", is_unicycle(scenario) ? "unicycle" : "integrator"},
      {"outcome", to_string(result.outcome)},
      {"steps", m.steps},
      {"dt", scenario.simulation.settings.dt},
      {"duration", m.duration},
      {"final_state", state_json(scenario, result.trajectory.states.back())},
      {"final_distance", finite_or_null(m.final_distance)},
      {"goal_tolerance", scenario.simulation.settings.goal_tolerance},
      {"outcome_step", result.outcome_step},
      {"final_gradient_norm", finite_or_null(m.final_gradient_norm)},
      {"min_clearance", clearances},
  };
  nlohmann::ordered_json with_metrics = json;
  nlohmann::ordered_json escapes = nlohmann::ordered_json::array();
  for (const Escape& escape : result.escapes) {
    escapes.push_back({{"step", escape.step},
                       {"t", escape.step * scenario.simulation.settings.dt},
                       {"x", escape.position.x()},
                       {"y", escape.position.y()}});
  }
  with_metrics["escapes"] = escapes;
  with_metrics["critical_points"] = critical_points_json(critical_points);
  for (Metric metric : all_metrics()) {
    if (metric == Metric::steps || metric == Metric::final_distance ||
        metric == Metric::final_gradient_norm) {
      continue;
    }
    const std::optional<double> value =
        metric_value(result, scenario.simulation.settings.dt, metric);
    with_metrics[std::string(to_string(metric))] = value ? finite_or_null(*value) : nullptr;
  }
  return with_metrics.dump(2) + "\n";
}

std::string run_summary(const Scenario& scenario, const std::string& scenario_file,
                        const SimulationResult& result,
                        const std::vector<CriticalPoint>& critical_points) {
  const RunMetrics& m = result.metrics;
  const SimulationSettings& settings = scenario.simulation.settings;
  std::string text = scenario_file + ": " + std::string(to_string(result.outcome)) + " after " +
                     std::to_string(m.steps) + " steps (t = " + fixed(m.duration, 2) + " s)\n";
  text += "  final position " + point_text(result.trajectory.states.back().position) + ", " +
          fixed(m.final_distance, 4) + " m from the goal (tolerance " +
          shortest(settings.goal_tolerance) + " m)\n";
  const double dt = settings.dt;
  if (m.time_to_reach) {
    text += "  first within tolerance at t = " + fixed(*m.time_to_reach, 2) + " s";
    text += m.time_to_settle ? ", settled from t = " + fixed(*m.time_to_settle, 2) + " s\n" : "\n";
  }
  if (result.outcome == Outcome::stalled) {
    text += "  stood still from t = " + fixed(result.outcome_step * dt, 2) +
            " s, |grad U| = " + shortest(m.final_gradient_norm) +
            " at the end: a local minimum of the potential\n";
  }
  for (const Escape& escape : result.escapes) {
    text += "  escaped a stall at " + point_text(escape.position) +
            ", t = " + fixed(escape.step * dt, 2) + " s\n";
  }
  if (result.outcome == Outcome::oscillating) {
    text += "  moving without approaching the goal from t = " + fixed(result.outcome_step * dt, 2) +
            " s\n";
  }
  const std::vector<std::string> obstacles = obstacle_names(scenario.simulation.field.environment);
  for (std::size_t i = 0; i < m.min_clearance.size(); ++i) {
    // Only a map without an occupied cell is infinitely far: it has nothing to be near.
    text +=
        std::isinf(m.min_clearance[i])
            ? "  no clearance to " + obstacles[i] + ": it has no occupied cell\n"
            : "  min clearance " + fixed(m.min_clearance[i], 4) + " m to " + obstacles[i] + "\n";
  }
  text += "  path length " + fixed(m.path_length, 4) + " m";
  text += m.path_ratio ? " (" + fixed(*m.path_ratio, 3) + " x the straight line)\n" : "\n";
  text += "  control effort " + fixed(m.control_effort, 3);
  if (m.turn_effort) text += ", turning " + fixed(*m.turn_effort, 3) + " rad";
  text += ", " + fixed(m.revolutions, 2) + " revolutions around the goal\n";
  return text + critical_points_text(scenario, critical_points);
}

std::string summary_csv_header() {
  std::string header = "outcome";
  for (Metric metric : all_metrics()) header += "," + std::string(to_string(metric));
  return header;
}

std::string summary_csv_cells(const RunSummary& run, double dt) {
  std::string cells;
  append_summary_csv_cells(cells, run, dt);
  return cells;
}

void append_summary_csv_cells(std::string& out, const RunSummary& run, double dt) {
  // The numbers go into one buffer on the stack and then into `out` at once.
  constexpr std::size_t kMostMetrics = 16;
  std::array<char, kMostMetrics*(kMaxTidyChars + 1)> numbers{};
  assert(all_metrics().size() <= kMostMetrics);
  char* end = numbers.data();
  for (Metric metric : all_metrics()) {
    *end++ = ',';
    if (const std::optional<double> value = metric_value(run, dt, metric)) {
      end = to_chars_tidy(end, *value);
    }
  }
  out += to_string(run.outcome);
  out.append(numbers.data(), end);
}

}  // namespace apfield
