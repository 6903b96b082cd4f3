// The Python module `apfield`: each function converts its arguments to the layers' structs, calls
// what the command line's subcommand calls, and converts the result back (docs/python.md).

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <system_error>
#include <utility>
#include <variant>
#include <vector>

#include "basin_object.h"
#include "input_error.h"
#include "long_call.h"
#include "run_object.h"
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "apfield/compare/image_compare.h"
#include "apfield/core/number_format.h"
#include "apfield/core/sweep_simulation.h"
#include "apfield/figure/image_format.h"
#include "apfield/io/atomic_file.h"
#include "apfield/io/scenario_file.h"
#include "apfield/report/render_scenario.h"
#include "apfield/report/study.h"
#include "apfield/version.h"

namespace py = pybind11;

namespace apfield::python {
namespace {

/// What errors call YAML text given to load() instead of a file.
constexpr const char* kTextFileName = "<string>";

/// The scenario file a scenario loaded from text renders as: its figures are scenario.EXT.
constexpr const char* kTextRenderFile = "scenario.yaml";

/// A loaded scenario file, Python's `apfield.Scenario`.
struct LoadedScenario {
  ScenarioDocument document;
  std::string file;  ///< the path as given, or kTextFileName
};

using ScenarioHandle = std::shared_ptr<LoadedScenario>;

/// A str, or the path of an os.PathLike, as text.
std::string path_text(const py::handle& path) {
  return py::str(py::module_::import("os").attr("fspath")(path));
}

/// True for text that can only be meant as a file: one line ending in .yaml or .yml (so that a
/// mistyped path says "no such file" rather than failing as YAML).
bool looks_like_path(const std::string& text) {
  const std::filesystem::path path(text);
  return text.find('\n') == std::string::npos &&
         (path.extension() == ".yaml" || path.extension() == ".yml");
}

ScenarioHandle load(const py::object& path_or_yaml) {
  const bool path_like = !py::isinstance<py::str>(path_or_yaml);
  const std::string text = path_like ? path_text(path_or_yaml) : path_or_yaml.cast<std::string>();
  std::error_code status;
  if (path_like || std::filesystem::exists(text, status) || looks_like_path(text)) {
    return std::make_shared<LoadedScenario>(
        LoadedScenario{value_or_raise(load_scenario_document(text)), text});
  }
  return std::make_shared<LoadedScenario>(
      LoadedScenario{value_or_raise(parse_scenario_document(text, kTextFileName)), kTextFileName});
}

std::string robot_name(const Scenario& scenario) {
  return std::holds_alternative<UnicycleRobot>(scenario.simulation.robot) ? "unicycle"
                                                                          : "integrator";
}

std::string study_name(const ScenarioStudy& study) {
  constexpr const char* kNames[] = {"run", "vary", "sweep", "basin"};
  static_assert(std::size(kNames) == std::variant_size_v<ScenarioStudy>);
  return kNames[study.index()];
}

std::string scenario_repr(const LoadedScenario& loaded) {
  const Scenario& scenario = loaded.document.scenario;
  const Environment& environment = scenario.simulation.field.environment;
  return "<apfield.Scenario " + loaded.file + ": " + robot_name(scenario) + ", " +
         std::to_string(environment.obstacles.size() + environment.polygons.size()) + " obstacles" +
         (environment.map ? " and a map, " : ", ") + study_name(loaded.document.study) + ">";
}

/// Bad input unless `low <= value <= high`, worded for the argument `name`.
void check_range(const char* name, double value, double low, double high) {
  if (value >= low && value <= high) return;
  raise_error({ErrorKind::bad_input, std::string(name) + ": " + shortest(value) +
                                         " is not in the range " + shortest(low) + " to " +
                                         shortest(high)});
}

Run simulate_scenario(const ScenarioHandle& loaded, const py::object& progress) {
  const std::shared_ptr<const Scenario> scenario(loaded, &loaded->document.scenario);
  SimulationResult result;
  run_long_call(
      [&](const std::atomic<bool>&, WorkProgress& work) {
        work.report(0, 1);
        result = simulate(scenario->simulation);
      },
      progress);
  return {scenario, std::move(result), "", std::nullopt};
}

Basin basin(const ScenarioHandle& loaded, int grid, std::optional<double> heading,
            std::optional<int> headings, const py::object& progress) {
  check_range("grid", grid, 2, kMaxBasinGrid);
  if (headings) check_range("headings", *headings, 2, kMaxBasinHeadings);
  const ScenarioDocument document = value_or_raise(basin_document(
      loaded->document, loaded->file, {grid, heading, headings, std::nullopt}, false));
  const BasinSpec spec = std::get<BasinSpec>(document.study);
  BasinInProgress map(document.scenario, spec.grid);
  run_long_call([&](const std::atomic<bool>& stop,
                    WorkProgress& work) { map.simulate(document.scenario, spec, stop, work); },
                progress);
  return std::move(map).finish();
}

/// One value of a swept key as YAML flow text: 20, 1e-05, true, [3, 3].
std::string value_text(const py::handle& value) {
  if (py::isinstance<py::bool_>(value)) return value.cast<bool>() ? "true" : "false";
  if (py::isinstance<py::str>(value)) return value.cast<std::string>();
  if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
    std::string text;
    for (const py::handle item : value) text += (text.empty() ? "" : ", ") + value_text(item);
    return "[" + text + "]";
  }
  const auto number = py::reinterpret_borrow<py::object>(value);
  if (py::hasattr(number, "__index__")) return py::str(py::int_(number));
  if (py::hasattr(number, "__float__")) return py::repr(py::float_(number));
  throw py::type_error("a swept value is a number, a bool, a string or a list of them, not " +
                       py::repr(value.get_type()).cast<std::string>());
}

/// The command line's `--set KEY=VALUES` for one entry of sweep()'s `set`: a list of values, or
/// a string as the command line takes it ("1,5,20", "1:20:5").
std::string set_option(const py::handle& key, const py::handle& values) {
  std::string text;
  if (py::isinstance<py::str>(values)) {
    text = values.cast<std::string>();
  } else {
    for (const py::handle value : values) text += (text.empty() ? "" : ",") + value_text(value);
  }
  return py::str(key).cast<std::string>() + "=" + text;
}

std::vector<Run> sweep(const ScenarioHandle& loaded, const py::dict& set,
                       const py::object& progress) {
  SweepRequest request;
  for (const auto& [key, values] : set) request.sets.push_back(set_option(key, values));
  ScenarioDocument document = value_or_raise(
      sweep_document(value_or_raise(parse_scenario_document(loaded->document.text, loaded->file,
                                                            request, loaded->document.folder)),
                     loaded->file));
  const auto plan =
      std::make_shared<const SweepPlan>(std::get<SweepPlan>(std::move(document.study)));
  std::optional<std::vector<SimulationResult>> results;
  run_long_call(
      [&](const std::atomic<bool>& stop, WorkProgress& work) {
        work.report(0, plan->runs.size());
        results = simulate_sweep(
            plan->runs.size(),
            [&plan](std::size_t r) -> const SimulationInput& {
              return plan->runs[r].scenario.simulation;
            },
            true, {.stop = &stop, .progress = [&work](std::size_t done, std::size_t total) {
                     work.report(done, total);
                   }});
      },
      progress);
  std::vector<Run> runs;
  for (std::size_t r = 0; r < plan->runs.size(); ++r) {
    runs.push_back({std::shared_ptr<const Scenario>(plan, &plan->runs[r].scenario),
                    std::move((*results)[r]), plan->runs[r].label, std::nullopt});
  }
  return runs;
}

/// The formats render() is given: names, or one string of them ("png", "png,svg").
std::vector<ImageFormat> image_formats(const py::object& formats) {
  std::vector<std::string> names;
  if (py::isinstance<py::str>(formats)) {
    std::string text = formats.cast<std::string>();
    for (std::size_t comma; (comma = text.find(',')) != std::string::npos;
         text.erase(0, comma + 1)) {
      names.push_back(text.substr(0, comma));
    }
    names.push_back(text);
  } else {
    for (const py::handle name : formats) names.push_back(py::str(name));
  }
  std::vector<ImageFormat> chosen;
  for (const std::string& name : names) {
    const auto format = image_format_from_string(name);
    if (!format) {
      raise_error({ErrorKind::bad_input, "formats: '" + name + "' is not one of png, svg, pdf"});
    }
    chosen.push_back(*format);
  }
  return chosen;
}

std::vector<std::string> render(const ScenarioHandle& loaded, const py::object& out_dir_path,
                                const py::object& formats, const py::object& progress) {
  const std::filesystem::path out_dir = path_text(out_dir_path);
  const std::vector<ImageFormat> chosen = image_formats(formats);
  if (auto failure = check_out_folder(out_dir, "out_dir")) raise_error(*failure);
  const bool from_text = loaded->file == kTextFileName;
  const std::filesystem::path scenario_file = from_text ? kTextRenderFile : loaded->file;
  std::optional<Error> failure;
  std::vector<std::string> written;
  run_long_call(
      [&](const std::atomic<bool>& stop, WorkProgress& work) {
        work.report(0, 1);
        auto rendered = render_scenario(loaded->document, scenario_file, out_dir,
                                        {.formats = chosen,
                                         .run_json = false,
                                         .stop = &stop,
                                         .progress = [&work](std::size_t done, std::size_t total) {
                                           work.report(done, total);
                                         }});
        if (!rendered) {
          failure = rendered.error();
          return;
        }
        failure = create_folder(out_dir);
        if (!failure) failure = write_files_atomically(rendered.value().outputs);
        for (const FileContent& file : rendered.value().outputs) {
          written.push_back(file.path.string());
        }
      },
      progress);
  if (failure) raise_error(*failure);
  return written;
}

py::object compare(const py::object& expected, const py::object& actual, double tolerance,
                   double threshold) {
  if (!(tolerance >= 0.0)) {
    raise_error({ErrorKind::bad_input,
                 "tolerance: expected an RMS of 0 or more, got " + shortest(tolerance)});
  }
  check_range("threshold", threshold, 0.0, 1.0);
  const std::string expected_file = path_text(expected);
  const std::string actual_file = path_text(actual);
  const CompareTolerance limits{.rms = tolerance, .pixel_threshold = threshold};
  const std::string name = std::filesystem::path(actual_file).stem().string();
  const auto compared = [&] {
    const py::gil_scoped_release released;
    return compare_png_files(expected_file, actual_file, limits);
  }();
  if (!compared && compared.error().kind == ErrorKind::bad_input) raise_error(compared.error());
  const std::string json = compared ? comparison_json(name, compared.value(), limits)
                                    : comparison_failure_json(name, compared.error());
  return py::module_::import("json").attr("loads")(json);
}

const Environment& environment(const LoadedScenario& loaded) {
  return loaded.document.scenario.simulation.field.environment;
}

py::tuple workspace_bounds(const LoadedScenario& loaded) {
  const Workspace& w = loaded.document.scenario.workspace;
  return py::make_tuple(w.x_min, w.x_max, w.y_min, w.y_max);
}

py::list obstacle_list(const LoadedScenario& loaded) {
  py::list obstacles;
  for (const Disc& disc : environment(loaded).obstacles) {
    py::dict entry;
    entry["center"] = py::make_tuple(disc.center.x(), disc.center.y());
    entry["radius"] = disc.radius;
    obstacles.append(entry);
  }
  for (const Polygon& polygon : environment(loaded).polygons) {
    py::list vertices;
    for (const Vec2& v : polygon.vertices) vertices.append(py::make_tuple(v.x(), v.y()));
    py::dict entry;
    entry["polygon"] = vertices;
    obstacles.append(entry);
  }
  return obstacles;
}

void add_scenario_class(py::module_& module) {
  py::class_<LoadedScenario, ScenarioHandle>(module, "Scenario",
                                             "A scenario file, loaded and checked.")
      .def_readonly("file", &LoadedScenario::file, "the file as named, or \"<string>\"")
      .def_property_readonly(
          "title", [](const LoadedScenario& loaded) { return loaded.document.scenario.title; },
          "the scenario's title, possibly empty")
      .def_property_readonly(
          "robot",
          [](const LoadedScenario& loaded) { return robot_name(loaded.document.scenario); },
          "\"integrator\" or \"unicycle\"")
      .def_property_readonly(
          "study", [](const LoadedScenario& loaded) { return study_name(loaded.document.study); },
          "what the file runs: \"run\", \"vary\" (figure.vary), \"sweep\" or \"basin\"")
      .def_property_readonly("workspace", &workspace_bounds, "(x_min, x_max, y_min, y_max), m")
      .def_property_readonly(
          "goal",
          [](const LoadedScenario& loaded) {
            return py::make_tuple(environment(loaded).goal.x(), environment(loaded).goal.y());
          },
          "(x, y), m")
      .def_property_readonly("obstacles", &obstacle_list,
                             "list of dicts, the discs {center: (x, y), radius} then the polygons "
                             "{polygon: [(x, y), ...]}, m; a map is not in it")
      .def_property_readonly(
          "yaml", [](const LoadedScenario& loaded) { return loaded.document.text; },
          "the file's text")
      .def("__repr__", &scenario_repr);
}

void add_functions(py::module_& module) {
  using namespace py::literals;
  module.def("load", &load, "path_or_yaml"_a,
             "Reads a scenario: the file at path_or_yaml when it exists (or is an os.PathLike, "
             "or one line ending in .yaml or .yml), else path_or_yaml as YAML text. Raises "
             "InputError.");
  module.def("simulate", &simulate_scenario, "scenario"_a, py::kw_only(), "progress"_a = py::none(),
             "Simulates the scenario once, as `apfield simulate` does. Returns a Run.");
  module.def("basin", &basin, "scenario"_a, "grid"_a, "heading"_a = py::none(),
             "headings"_a = py::none(), py::kw_only(), "progress"_a = py::none(),
             "The basin map `apfield basin --grid GRID [--heading H | --headings N]` computes. "
             "Returns a Basin.");
  module.def("sweep", &sweep, "scenario"_a, "set"_a = py::dict(), py::kw_only(),
             "progress"_a = py::none(),
             "The runs of `apfield sweep --set KEY=V1,V2 ...`, one per combination of the values, "
             "the first key varying fastest. `set` maps key paths to a list of values or to the "
             "command line's text (\"1:20:5\"); empty, the file's sweep: section. Returns a "
             "list of Run.");
  module.def("render", &render, "scenario"_a, "out_dir"_a, "formats"_a = py::make_tuple("png"),
             py::kw_only(), "progress"_a = py::none(),
             "Draws the scenario's figure into out_dir (created when missing) as `apfield render "
             "--out OUT_DIR --format FORMATS` does. Returns the files written.");
  module.def("compare", &compare, "expected"_a, "actual"_a, "tolerance"_a = 0.0,
             "threshold"_a = 0.1,
             "Compares two PNG files as `apfield compare --json --tolerance T --threshold H` "
             "does. Returns its JSON as a dict.");
}

}  // namespace
}  // namespace apfield::python

PYBIND11_MODULE(apfield, module) {
  using namespace apfield::python;
  module.doc() = "apfield: artificial potential field navigation, simulated and drawn.";
  module.attr("__version__") = apfield::kVersion;
  add_input_error(module);
  add_scenario_class(module);
  add_run_class(module);
  add_basin_class(module);
  add_functions(module);
}
