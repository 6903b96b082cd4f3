#include "apfield/io/scenario_file.h"

#include <fstream>
#include <limits>
#include <sstream>
#include <system_error>

#include "figure_section.h"
#include "map_section.h"
#include "placement.h"
#include "polygon_shape.h"
#include "sweep_section.h"
#include "yaml_reader.h"

#include "apfield/core/number_format.h"

namespace apfield {
namespace {

using detail::MapCache;
using detail::YamlReader;

std::string describe_point(const Vec2& p) {
  return "(" + shortest(p.x()) + ", " + shortest(p.y()) + ")";
}

std::string describe_workspace(const Workspace& w) {
  return "[" + shortest(w.x_min) + ", " + shortest(w.x_max) + "] x [" + shortest(w.y_min) + ", " +
         shortest(w.y_max) + "]";
}

/// Reads one scenario document; each member reads one section of the schema. Its maps come from
/// `maps`, which the readers of one document's variants and sweep runs share.
class ScenarioReader {
 public:
  ScenarioReader(const std::string& file_name, MapCache& maps) : yaml_(file_name), maps_(maps) {}

  Scenario read(const YAML::Node& root) {
    if (!root.IsDefined() || root.IsNull()) {
      yaml_.fail_at(YAML::Mark::null_mark(),
                    "the file is empty; a scenario is a mapping with keys workspace (or map), "
                    "goal, obstacles and robot (see docs/scenarios.md)");
    }
    yaml_.expect_keys(root, "",
                      {"title", "workspace", "map", "goal", "obstacles", "robot", "potential",
                       "simulation", "figure", "sweep", "basin"});
    Scenario scenario;
    if (root["title"]) scenario.title = yaml_.text(root["title"], "title");
    Environment& environment = scenario.simulation.field.environment;
    if (root["map"]) environment.map = detail::read_map_section(yaml_, root["map"], maps_);
    // A map's extent is the workspace unless the file says otherwise; without one it is required.
    scenario.workspace = environment.map && !root["workspace"]
                             ? grid_extent(environment.map->grid)
                             : read_workspace(yaml_.required(root, "", "workspace"));
    if (root["obstacles"] || !environment.map) {
      read_obstacles(yaml_.required(root, "", "obstacles"), environment);
    }
    const YAML::Node robot = yaml_.required(root, "", "robot");
    if (robot.IsMap() && robot["radius"]) {
      environment.robot_radius = yaml_.non_negative(robot["radius"], "robot.radius");
    }
    const YAML::Node goal = yaml_.required(root, "", "goal");
    environment.goal = yaml_.point(goal, "goal");
    check_free(goal, "goal", environment.goal, scenario);
    read_robot(robot, scenario);
    scenario.simulation.field.terms = read_potential(root["potential"], scenario);
    if (root["simulation"]) scenario.simulation.settings = read_settings(root["simulation"]);
    saturate_by_default(root["robot"], scenario.simulation);
    return scenario;
  }

 private:
  Workspace read_workspace(const YAML::Node& node) const {
    const std::vector<double> v = yaml_.numbers(node, "workspace", 4, "[xmin, xmax, ymin, ymax]");
    const Workspace workspace{v[0], v[1], v[2], v[3]};
    if (!(workspace.x_min < workspace.x_max) || !(workspace.y_min < workspace.y_max)) {
      yaml_.fail(node, "workspace",
                 "must have xmin < xmax and ymin < ymax, got " + describe_workspace(workspace));
    }
    return workspace;
  }

  /// The discs and polygons of `obstacles:`, into `environment`. The discs come first, so that
  /// the file's numbering of its obstacles is the environment's (discs, polygons, the map).
  void read_obstacles(const YAML::Node& node, Environment& environment) const {
    if (!node.IsSequence()) {
      yaml_.fail(node, "obstacles",
                 "expected a list of discs {center: [x, y], radius: R} and polygons "
                 "{polygon: [[x, y], ...]} (or [] for none), got " +
                     detail::describe(node));
    }
    if (node.size() > kMaxObstacles) {
      yaml_.fail(node, "obstacles",
                 std::to_string(node.size()) + " obstacles is more than the limit of " +
                     std::to_string(kMaxObstacles) + " (each costs work at every step)");
    }
    for (std::size_t i = 0; i < node.size(); ++i) {
      const std::string path = "obstacles[" + std::to_string(i) + "]";
      const YAML::Node entry = node[i];
      if (entry.IsMap() && entry["polygon"]) {
        yaml_.expect_keys(entry, path, {"polygon"});
        environment.polygons.push_back(read_polygon(entry["polygon"], path + ".polygon"));
        continue;
      }
      yaml_.expect_keys(entry, path, {"center", "radius"});
      if (!environment.polygons.empty()) {
        yaml_.fail(entry, path,
                   "a disc after a polygon: list the discs first, then the polygons, so that "
                   "the file numbers its obstacles as the results do (clearances, vortex senses)");
      }
      environment.obstacles.push_back(
          {yaml_.point(yaml_.required(entry, path, "center"), path + ".center"),
           yaml_.non_negative(yaml_.required(entry, path, "radius"), path + ".radius")});
    }
  }

  Polygon read_polygon(const YAML::Node& node, const std::string& path) const {
    if (!node.IsSequence()) {
      yaml_.fail(node, path,
                 "expected a list of vertices [[x, y], ...], got " + detail::describe(node));
    }
    if (node.size() > detail::kMaxPolygonVertices) {
      yaml_.fail(node, path,
                 std::to_string(node.size()) + " vertices is more than the limit of " +
                     std::to_string(detail::kMaxPolygonVertices) +
                     " (its edges are checked pairwise for crossings)");
    }
    Polygon polygon;
    for (std::size_t k = 0; k < node.size(); ++k) {
      polygon.vertices.push_back(yaml_.point(node[k], path + "[" + std::to_string(k) + "]"));
    }
    if (const auto problem = detail::polygon_problem(polygon.vertices)) {
      yaml_.fail(node, path, *problem);
    }
    return polygon;
  }

  /// Fails when a robot centred at p, read from `node`, would overlap an obstacle, or when p is
  /// outside the workspace.
  void check_free(const YAML::Node& node, const std::string& path, const Vec2& p,
                  const Scenario& scenario) const {
    if (const auto problem = detail::placement_problem(scenario.simulation.field.environment, p)) {
      yaml_.fail(node, path, *problem);
    }
    if (!contains(scenario.workspace, p)) {
      yaml_.fail(node, path,
                 describe_point(p) + " is outside the workspace " +
                     describe_workspace(scenario.workspace));
    }
  }

  void read_robot(const YAML::Node& node, Scenario& scenario) const {
    yaml_.expect_keys(
        node, "robot",
        {"model", "radius", "start", "gains", "controller", "limits", "dead_band", "offset"});
    const std::string model = yaml_.choice(yaml_.required(node, "robot", "model"), "robot.model",
                                           {"integrator", "unicycle"});
    const bool unicycle = model == "unicycle";
    scenario.simulation.start = read_start(yaml_.required(node, "robot", "start"), unicycle);
    check_free(node["start"]["position"], "robot.start.position",
               scenario.simulation.start.position, scenario);
    const YAML::Node gains = node["gains"];
    if (!unicycle) {
      for (const char* key : {"gains", "controller", "limits", "dead_band", "offset"}) {
        if (node[key]) {
          yaml_.fail(node[key], std::string("robot.") + key,
                     std::string("only the unicycle model has ") + key +
                         "; remove it or set robot.model: unicycle");
        }
      }
      scenario.simulation.robot = IntegratorRobot{};
      return;
    }
    UnicycleRobot robot;
    if (gains) {
      yaml_.expect_keys(gains, "robot.gains", {"speed", "heading"});
      if (gains["speed"]) robot.speed_gain = yaml_.positive(gains["speed"], "robot.gains.speed");
      if (gains["heading"]) {
        robot.heading_gain = yaml_.positive(gains["heading"], "robot.gains.heading");
      }
    }
    read_controller(node, robot);
    scenario.simulation.robot = robot;
  }

  /// A robot named saturated saturates even when its file gives no limits: the speed capped at
  /// kSaturatedSpeedLimit and a dead band as wide as the goal tolerance, so that it parks where
  /// the run counts as reached instead of circling the goal. What the file gives wins.
  static void saturate_by_default(const YAML::Node& node, SimulationInput& simulation) {
    auto* robot = std::get_if<UnicycleRobot>(&simulation.robot);
    if (robot == nullptr || robot->controller != UnicycleController::saturated) return;
    if (!node["limits"] || !node["limits"]["speed"]) robot->limits.speed = kSaturatedSpeedLimit;
    if (!node["dead_band"]) robot->dead_band = simulation.settings.goal_tolerance;
  }

  void read_controller(const YAML::Node& node, UnicycleRobot& robot) const {
    if (node["controller"]) {
      const std::string name = yaml_.choice(node["controller"], "robot.controller",
                                            {"lab", "saturated", "offset_point"});
      robot.controller = name == "saturated"      ? UnicycleController::saturated
                         : name == "offset_point" ? UnicycleController::offset_point
                                                  : UnicycleController::lab;
    }
    if (const YAML::Node limits = node["limits"]) {
      yaml_.expect_keys(limits, "robot.limits", {"speed", "turn_rate", "acceleration"});
      if (limits["speed"])
        robot.limits.speed = yaml_.positive(limits["speed"], "robot.limits.speed");
      if (limits["turn_rate"]) {
        robot.limits.turn_rate = yaml_.positive(limits["turn_rate"], "robot.limits.turn_rate");
      }
      if (limits["acceleration"]) {
        robot.limits.acceleration =
            yaml_.positive(limits["acceleration"], "robot.limits.acceleration");
      }
    }
    if (node["dead_band"]) {
      if (robot.controller != UnicycleController::saturated) {
        yaml_.fail(node["dead_band"], "robot.dead_band", "only the saturated controller has one");
      }
      robot.dead_band = yaml_.non_negative(node["dead_band"], "robot.dead_band");
    }
    if (node["offset"]) {
      if (robot.controller != UnicycleController::offset_point) {
        yaml_.fail(node["offset"], "robot.offset", "only the offset_point controller has one");
      }
      robot.offset = yaml_.positive(node["offset"], "robot.offset");
    }
  }

  RobotState read_start(const YAML::Node& node, bool unicycle) const {
    yaml_.expect_keys(node, "robot.start", {"position", "speed", "heading"});
    RobotState start;
    start.position =
        yaml_.point(yaml_.required(node, "robot.start", "position"), "robot.start.position");
    for (const char* key : {"speed", "heading"}) {
      const std::string path = std::string("robot.start.") + key;
      if (!unicycle && node[key]) {
        yaml_.fail(node[key], path,
                   std::string("only the unicycle model has a ") + key +
                       "; remove it or set robot.model: unicycle");
      }
    }
    if (unicycle) {
      start.speed = yaml_.number(yaml_.required(node, "robot.start", "speed"), "robot.start.speed");
      start.heading =
          yaml_.number(yaml_.required(node, "robot.start", "heading"), "robot.start.heading");
    }
    return start;
  }

  std::vector<PotentialTerm> read_potential(const YAML::Node& node,
                                            const Scenario& scenario) const {
    PotentialTerm attractive = QuadraticAttraction{};
    PotentialTerm repulsive = InverseRepulsion{};
    if (node) {
      yaml_.expect_keys(node, "potential", {"attractive", "repulsive", "vortex"});
      if (node["attractive"]) attractive = read_attractive(node["attractive"], scenario);
      if (node["repulsive"]) repulsive = read_repulsive(node["repulsive"]);
    }
    if (std::holds_alternative<NavigationFunction>(attractive)) {
      if (node["repulsive"]) {
        yaml_.fail(node["repulsive"], "potential.repulsive",
                   "a navigation function holds the obstacles itself: remove the repulsive term");
      }
      if (node["vortex"]) {
        yaml_.fail(node["vortex"], "potential.vortex",
                   "a navigation function is the whole potential: remove the vortex");
      }
      return {attractive};
    }
    if (node && node["vortex"]) {
      const YAML::Node vortex = node["vortex"];
      yaml_.expect_keys(vortex, "potential.vortex", {"weight", "influence"});
      return {attractive, repulsive,
              VortexTerm{read_weight(vortex, "potential.vortex"),
                         yaml_.positive(yaml_.required(vortex, "potential.vortex", "influence"),
                                        "potential.vortex.influence")}};
    }
    return {attractive, repulsive};
  }

  double read_weight(const YAML::Node& node, const std::string& path) const {
    return node["weight"] ? yaml_.non_negative(node["weight"], path + ".weight") : 1.0;
  }

  PotentialTerm read_attractive(const YAML::Node& node, const Scenario& scenario) const {
    const std::string path = "potential.attractive";
    if (!node.IsMap()) yaml_.expect_keys(node, path, {"shape"});
    const std::string shape =
        node["shape"] ? yaml_.choice(node["shape"], path + ".shape",
                                     {"quadratic", "conic", "hybrid", "navigation_function"})
                      : "quadratic";
    if (shape == "hybrid") {
      yaml_.expect_keys(node, path, {"shape", "weight", "threshold"});
      return HybridAttraction{
          read_weight(node, path),
          yaml_.positive(yaml_.required(node, path, "threshold"), path + ".threshold")};
    }
    if (shape == "navigation_function") {
      yaml_.expect_keys(node, path, {"shape", "k", "bound"});
      const Environment& environment = scenario.simulation.field.environment;
      if (environment.map || !environment.polygons.empty()) {
        yaml_.fail(node["shape"], path + ".shape",
                   std::string("the navigation function is defined among discs only, and this "
                               "scenario has ") +
                       (environment.map ? "a map" : "polygons"));
      }
      return read_navigation_function(node, path, scenario);
    }
    yaml_.expect_keys(node, path, {"shape", "weight"});
    if (shape == "conic") return ConicAttraction{read_weight(node, path)};
    return QuadraticAttraction{read_weight(node, path)};
  }

  NavigationFunction read_navigation_function(const YAML::Node& node, const std::string& path,
                                              const Scenario& scenario) const {
    NavigationFunction nf;
    if (node["k"]) nf.k = yaml_.positive(node["k"], path + ".k");
    const YAML::Node bound = yaml_.required(node, path, "bound");
    yaml_.expect_keys(bound, path + ".bound", {"center", "radius"});
    nf.bound = {
        yaml_.point(yaml_.required(bound, path + ".bound", "center"), path + ".bound.center"),
        yaml_.positive(yaml_.required(bound, path + ".bound", "radius"), path + ".bound.radius")};
    const Environment& environment = scenario.simulation.field.environment;
    // The robot's rim, and every disc grown by the robot's radius, must lie inside the bound.
    const double r = environment.robot_radius;
    auto inside = [&](const Vec2& p, double margin) {
      return (p - nf.bound.center).norm() + margin < nf.bound.radius;
    };
    if (!inside(environment.goal, r) || !inside(scenario.simulation.start.position, r)) {
      yaml_.fail(bound, path + ".bound",
                 r > 0.0
                     ? "the robot at the goal and at the start must lie inside the bounding disc"
                     : "the goal and the start must lie inside the bounding disc");
    }
    for (std::size_t i = 0; i < environment.obstacles.size(); ++i) {
      if (!inside(environment.obstacles[i].center, environment.obstacles[i].radius + r)) {
        yaml_.fail(bound, path + ".bound",
                   "obstacles[" + std::to_string(i) + "] is not inside the bounding disc");
      }
    }
    return nf;
  }

  PotentialTerm read_repulsive(const YAML::Node& node) const {
    const std::string path = "potential.repulsive";
    if (!node.IsMap()) yaml_.expect_keys(node, path, {"shape"});
    const std::string shape = node["shape"] ? yaml_.choice(node["shape"], path + ".shape",
                                                           {"inverse", "khatib", "ge_cui"})
                                            : "inverse";
    if (shape == "inverse") {
      yaml_.expect_keys(node, path, {"shape", "weight"});
      return InverseRepulsion{read_weight(node, path)};
    }
    if (shape == "khatib") {
      yaml_.expect_keys(node, path, {"shape", "weight", "influence"});
    } else {
      yaml_.expect_keys(node, path, {"shape", "weight", "influence", "exponent"});
    }
    const double weight = read_weight(node, path);
    const double influence =
        yaml_.positive(yaml_.required(node, path, "influence"), path + ".influence");
    if (shape == "khatib") return KhatibRepulsion{weight, influence};
    const double exponent =
        node["exponent"] ? yaml_.positive(node["exponent"], path + ".exponent") : 2.0;
    return GeCuiRepulsion{weight, influence, exponent};
  }

  SimulationSettings read_settings(const YAML::Node& node) const {
    yaml_.expect_keys(node, "simulation",
                      {"dt", "steps", "goal_tolerance", "stop_at_goal", "stall_gradient",
                       "stall_speed", "outcome_window", "oscillation_progress", "safety_distance",
                       "integrator", "collision", "max_step_fraction", "escape"});
    SimulationSettings settings;
    if (node["dt"]) {
      settings.dt = yaml_.positive(node["dt"], "simulation.dt");
      if (settings.dt > kMaxTimeStep) {
        yaml_.fail(node["dt"], "simulation.dt",
                   "must be at most " + shortest(kMaxTimeStep) +
                       " s: an Euler step that long says nothing about the motion, got " +
                       shortest(settings.dt));
      }
    }
    if (node["steps"]) {
      settings.steps =
          static_cast<int>(yaml_.whole_number(node["steps"], "simulation.steps", 1, kMaxSteps,
                                              "a stored run costs about 50 bytes a step"));
    }
    if (node["goal_tolerance"]) {
      settings.goal_tolerance = yaml_.positive(node["goal_tolerance"], "simulation.goal_tolerance");
    }
    if (node["stop_at_goal"]) {
      settings.stop_at_goal = yaml_.boolean(node["stop_at_goal"], "simulation.stop_at_goal");
    }
    if (node["stall_gradient"]) {
      settings.stall_gradient = yaml_.positive(node["stall_gradient"], "simulation.stall_gradient");
    }
    if (node["stall_speed"]) {
      settings.stall_speed = yaml_.positive(node["stall_speed"], "simulation.stall_speed");
    }
    if (node["outcome_window"]) {
      settings.outcome_window = yaml_.positive(node["outcome_window"], "simulation.outcome_window");
    }
    if (node["oscillation_progress"]) {
      settings.oscillation_progress =
          yaml_.positive(node["oscillation_progress"], "simulation.oscillation_progress");
    }
    if (node["safety_distance"]) {
      settings.safety_distance =
          yaml_.non_negative(node["safety_distance"], "simulation.safety_distance");
    }
    if (node["integrator"]) {
      settings.integrator =
          yaml_.choice(node["integrator"], "simulation.integrator", {"euler", "rk4"}) == "rk4"
              ? Integrator::rk4
              : Integrator::euler;
    }
    if (node["collision"]) {
      settings.collision =
          yaml_.choice(node["collision"], "simulation.collision", {"endpoint", "swept"}) == "swept"
              ? CollisionCheck::swept
              : CollisionCheck::endpoint;
    }
    if (node["max_step_fraction"]) {
      const double fraction =
          yaml_.positive(node["max_step_fraction"], "simulation.max_step_fraction");
      if (fraction > 1.0) {
        yaml_.fail(node["max_step_fraction"], "simulation.max_step_fraction",
                   "must be at most 1 (a step may go as far as the clearance it starts from)");
      }
      settings.max_step_fraction = fraction;
    }
    if (node["escape"]) settings.escape = read_escape(node["escape"]);
    return settings;
  }

  EscapeSettings read_escape(const YAML::Node& node) const {
    const std::string path = "simulation.escape";
    yaml_.expect_keys(node, path, {"method", "max_escapes", "duration", "speed", "seed", "offset"});
    EscapeSettings escape;
    const std::string method = yaml_.choice(yaml_.required(node, path, "method"), path + ".method",
                                            {"none", "random_walk", "virtual_obstacle"});
    escape.method = method == "random_walk"        ? EscapeMethod::random_walk
                    : method == "virtual_obstacle" ? EscapeMethod::virtual_obstacle
                                                   : EscapeMethod::none;
    if (node["max_escapes"]) {
      escape.max_escapes = static_cast<int>(yaml_.whole_number(
          node["max_escapes"], path + ".max_escapes", 1, 1000, "each escape adds work"));
    }
    if (node["duration"]) escape.duration = yaml_.positive(node["duration"], path + ".duration");
    if (node["speed"]) escape.speed = yaml_.positive(node["speed"], path + ".speed");
    if (node["seed"]) {
      escape.seed = static_cast<std::uint64_t>(yaml_.whole_number(
          node["seed"], path + ".seed", 0, std::numeric_limits<long long>::max(), "a seed"));
    }
    if (node["offset"]) escape.offset = yaml_.positive(node["offset"], path + ".offset");
    return escape;
  }

  YamlReader yaml_;
  MapCache& maps_;
};

BasinSpec read_basin(const YamlReader& yaml, const YAML::Node& node, const Scenario& scenario) {
  yaml.expect_keys(node, "basin", {"grid", "heading", "headings", "color"});
  if (broken_basin_rule(scenario, false, false)) {
    yaml.fail(node, "basin",
              "a basin map needs a square workspace (its N x N cells are square), got " +
                  describe_workspace(scenario.workspace));
  }
  BasinSpec spec;
  spec.grid =
      static_cast<int>(yaml.whole_number(yaml.required(node, "basin", "grid"), "basin.grid", 2,
                                         kMaxBasinGrid, "each cell is a full simulation"));
  const bool heading = static_cast<bool>(node["heading"]);
  const bool headings = static_cast<bool>(node["headings"]);
  if (const auto rule = broken_basin_rule(scenario, heading, headings)) {
    const std::string key = heading ? "heading" : "headings";
    if (*rule == BasinRule::heading_needs_unicycle) {
      yaml.fail(node[key], "basin." + key, "only a unicycle has a heading");
    }
    yaml.fail(node["headings"], "basin.headings",
              "give one heading, or a number of headings for the worst case, not both");
  }
  if (heading) spec.heading = yaml.number(node["heading"], "basin.heading");
  if (headings) {
    spec.headings = static_cast<int>(yaml.whole_number(
        node["headings"], "basin.headings", 2, kMaxBasinHeadings, "each heading is a whole map"));
  }
  return spec;
}

/// How the `basin:` section's `color` has the map drawn.
BasinColoring read_basin_coloring(const YamlReader& yaml, const YAML::Node& color) {
  return yaml.choice(color, "basin.color", {"outcome", "time"}) == "time" ? BasinColoring::time
                                                                          : BasinColoring::outcome;
}

/// Fails when the file asks for two ways of running at once.
void check_one_study(const YamlReader& yaml, const YAML::Node& root, bool sweep) {
  const YAML::Node figure = root["figure"];
  const YAML::Node vary = figure ? figure["vary"] : YAML::Node(YAML::NodeType::Undefined);
  const YAML::Node basin = root["basin"];
  if (sweep && vary) yaml.fail(vary, "figure.vary", "a sweep varies its keys in sweep.set");
  if (sweep && basin) yaml.fail(basin, "basin", "a file is a sweep or a basin map, not both");
  if (basin && vary) yaml.fail(vary, "figure.vary", "a basin map draws one scenario");
  if ((sweep || basin) && figure && figure["kind"] && figure["kind"].Scalar() == "surface") {
    yaml.fail(figure["kind"], "figure.kind", "a sweep or basin map is drawn as a map");
  }
  for (const char* key : {"annotations", "inset"}) {
    if ((sweep || basin) && figure && figure[key]) {
      yaml.fail(figure[key], std::string("figure.") + key,
                "is drawn on one run's map, not on a sweep or basin map");
    }
  }
}

/// Where `text` stops being UTF-8, if it does (yaml-cpp would guess another encoding from a byte
/// order mark, or take the bytes as Latin-1, and report nonsense).
std::optional<std::size_t> first_invalid_utf8(std::string_view text) {
  std::size_t i = 0;
  while (i < text.size()) {
    const auto lead = static_cast<unsigned char>(text[i]);
    const std::size_t length = lead < 0x80           ? 1
                               : (lead >> 5) == 0x6  ? 2
                               : (lead >> 4) == 0xE  ? 3
                               : (lead >> 3) == 0x1E ? 4
                                                     : 0;
    if (length == 0 || i + length > text.size()) return i;
    for (std::size_t k = 1; k < length; ++k) {
      if ((static_cast<unsigned char>(text[i + k]) >> 6) != 0x2) return i;
    }
    i += length;
  }
  return std::nullopt;
}

Error file_error(const std::filesystem::path& path, const std::string& message) {
  return input_error({path.string(), 0, 0}, message);
}

Error size_error(const std::string& file_name, std::uintmax_t size) {
  return input_error({file_name, 0, 0}, std::to_string(size) + " bytes is more than the limit of " +
                                            std::to_string(kMaxScenarioFileBytes) +
                                            " bytes for a scenario file");
}

}  // namespace

std::optional<BasinRule> broken_basin_rule(const Scenario& scenario, bool heading, bool headings) {
  const Workspace& w = scenario.workspace;
  if (w.x_max - w.x_min != w.y_max - w.y_min) return BasinRule::square_workspace;
  if ((heading || headings) && !std::holds_alternative<UnicycleRobot>(scenario.simulation.robot)) {
    return BasinRule::heading_needs_unicycle;
  }
  if (heading && headings) return BasinRule::one_heading_option;
  return std::nullopt;
}

Result<ScenarioDocument, Error> parse_scenario_document(std::string_view yaml,
                                                        const std::string& file_name,
                                                        const SweepRequest& sweep,
                                                        const std::filesystem::path& folder) {
  if (yaml.size() > kMaxScenarioFileBytes) return size_error(file_name, yaml.size());
  if (const auto bad = first_invalid_utf8(yaml)) {
    return file_error(file_name, "not UTF-8 text (byte " + std::to_string(*bad + 1) +
                                     " is not part of a UTF-8 character); save it as UTF-8");
  }
  try {
    const YAML::Node root = YAML::Load(std::string(yaml));
    const YamlReader yaml_reader(file_name);
    MapCache maps(folder);
    ScenarioDocument document;
    document.text = std::string(yaml);
    document.folder = folder;
    document.scenario = ScenarioReader(file_name, maps).read(root);
    const bool sweeps = root["sweep"] || !sweep.sets.empty();
    check_one_study(yaml_reader, root, sweeps);
    const YAML::Node absent(YAML::NodeType::Undefined);
    const YAML::Node figure = root["figure"];
    if (figure)
      document.figure = detail::read_figure_section(yaml_reader, figure, document.scenario);
    const YAML::Node vary = figure ? figure["vary"] : absent;
    const auto read = [&](const YAML::Node& variant) {
      return ScenarioReader(file_name, maps).read(variant);
    };
    if (vary) {
      VariedRuns varied{detail::varied_key(yaml_reader, vary), {}};
      for (auto& [label, scenario] :
           detail::read_variants(yaml_reader, root, document.scenario, vary, read)) {
        detail::check_figure_fits(yaml_reader, vary, document.figure, scenario);
        varied.runs.push_back({label, std::move(scenario)});
      }
      document.figure.varied_numbers = detail::varied_numbers(yaml_reader, vary, document.scenario);
      document.study = std::move(varied);
    } else if (sweeps) {
      document.study = detail::read_sweep(yaml_reader, root, document.scenario, sweep, read);
    } else if (root["basin"]) {
      document.study = read_basin(yaml_reader, root["basin"], document.scenario);
      if (const YAML::Node color = root["basin"]["color"]) {
        document.figure.basin_coloring = read_basin_coloring(yaml_reader, color);
      }
    }
    document.maps = maps.maps();
    return document;
  } catch (const detail::ReadFailure& failure) {
    return failure.error;
  } catch (const YAML::Exception& error) {
    return detail::yaml_syntax_error(file_name, error);
  }
}

Result<ScenarioDocument, Error> load_scenario_document(const std::filesystem::path& path,
                                                       const SweepRequest& sweep) {
  std::error_code status;
  if (!std::filesystem::exists(path, status)) return file_error(path, "no such file");
  if (!std::filesystem::is_regular_file(path, status)) {
    return file_error(path, "not a regular file (a scenario is a .yaml file)");
  }
  const std::uintmax_t size = std::filesystem::file_size(path, status);
  if (status) return file_error(path, "cannot read: " + status.message());
  // Refused before it is read, so that a wrong path to a vast file costs nothing.
  if (size > kMaxScenarioFileBytes) return size_error(path.string(), size);
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in) return file_error(path, "cannot read the file");
  return parse_scenario_document(text.str(), path.string(), sweep, path.parent_path());
}

Result<Scenario, Error> parse_scenario(std::string_view yaml, const std::string& file_name) {
  auto document = parse_scenario_document(yaml, file_name);
  if (!document) return document.error();
  return std::move(document).value().scenario;
}

Result<Scenario, Error> load_scenario(const std::filesystem::path& path) {
  auto document = load_scenario_document(path);
  if (!document) return document.error();
  return std::move(document).value().scenario;
}

}  // namespace apfield
