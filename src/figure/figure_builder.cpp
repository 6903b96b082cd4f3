#include <algorithm>
#include <cassert>
#include <cmath>
#include <numbers>
#include <sstream>

#include "figure_parts.h"

#include "apfield/core/outcome.h"

namespace apfield {
namespace {

using detail::FigureBuilder;
using detail::same_obstacles;
using detail::series_color;
using palette::kEnd;
using palette::kPath;

std::string number(double x) {
  std::ostringstream text;
  text << x;
  return text.str();
}

Axes single_run_axes(const FigureBuilder& builder, const FigureRun& run) {
  Axes axes = builder.base_axes(*run.scenario);
  builder.add_background(axes, *run.scenario);
  builder.add_obstacles(axes, *run.scenario);
  builder.add_path(axes, run, kPath, "trajectory", true);
  builder.add_poses(axes, run);
  builder.add_start(axes, *run.scenario);
  builder.add_end(axes, run, kEnd);
  builder.add_goal(axes, *run.scenario);
  return axes;
}

Axes overlay_axes(const FigureBuilder& builder, const std::vector<FigureRun>& runs) {
  const Scenario& first = *runs.front().scenario;
  Axes axes = builder.base_axes(first);
  builder.add_background(axes, first);
  const bool shared_obstacles = same_obstacles(runs);
  if (shared_obstacles) builder.add_obstacles(axes, first);
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const Color color = series_color(i, runs.size());
    if (!shared_obstacles) builder.add_obstacle_outlines(axes, *runs[i].scenario, color);
    builder.add_path(axes, runs[i], color, runs[i].label, i == 0);
  }
  builder.add_start(axes, first);
  // Each run's end in its own colour, so that a reader can tell which path ended where.
  for (std::size_t i = 0; i < runs.size(); ++i) {
    builder.add_end(axes, runs[i], series_color(i, runs.size()));
  }
  builder.add_goal(axes, first);
  return axes;
}

}  // namespace

namespace detail {

Color series_color(std::size_t index, std::size_t count) {
  if (count <= 1) return kPath;
  return color_at(ColorMap::viridis,
                  0.82 * static_cast<double>(index) / static_cast<double>(count - 1));
}

int panel_columns(const FigureSpec& spec, std::size_t runs) {
  if (runs <= 1 || spec.layout != VariationLayout::panels) return 1;
  return spec.columns > 0 ? spec.columns : static_cast<int>(std::ceil(std::sqrt(runs)));
}

double percentile(std::vector<double> values, double fraction) {
  if (values.empty()) return 0.0;
  const auto k = static_cast<std::size_t>(fraction * static_cast<double>(values.size() - 1));
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(k), values.end());
  return values[k];
}

Axes workspace_axes(const FigureSpec& spec, const Scenario& scenario) {
  return FigureBuilder(spec, 1).base_axes(scenario);
}

void add_obstacle_layers(const FigureSpec& spec, Axes& axes, const Scenario& scenario) {
  FigureBuilder(spec, 1).add_obstacles(axes, scenario);
}

void add_goal_layer(const FigureSpec& spec, Axes& axes, const Scenario& scenario) {
  FigureBuilder(spec, 1).add_goal(axes, scenario);
}

Axes trajectories_axes(const FigureSpec& spec, const std::vector<FigureRun>& runs) {
  const FigureBuilder builder(spec, 1);
  return runs.size() == 1 ? single_run_axes(builder, runs.front()) : overlay_axes(builder, runs);
}

}  // namespace detail

bool FigureSpec::shows(FigureElement element) const {
  return std::find(show.begin(), show.end(), element) != show.end();
}

std::string parameter_line(const Scenario& scenario) {
  const SimulationInput& input = scenario.simulation;
  std::string line;
  if (const auto* unicycle = std::get_if<UnicycleRobot>(&input.robot)) {
    line = "unicycle (K₁ = " + number(unicycle->speed_gain) +
           ", K₂ = " + number(unicycle->heading_gain);
    if (unicycle->controller == UnicycleController::saturated) line += ", saturated";
    if (unicycle->controller == UnicycleController::offset_point) {
      line += ", offset point ℓ = " + number(unicycle->offset) + " m";
    }
    line += ")";
  } else {
    line = "single integrator";
  }
  for (const PotentialTerm& term : input.field.terms) {
    if (const auto* q = std::get_if<QuadraticAttraction>(&term))
      line += " · α = " + number(q->weight);
    if (const auto* c = std::get_if<ConicAttraction>(&term)) {
      line += " · α = " + number(c->weight) + " (conic)";
    }
    if (const auto* r = std::get_if<InverseRepulsion>(&term)) line += " · β = " + number(r->weight);
    if (const auto* h = std::get_if<HybridAttraction>(&term)) {
      line += " · ζ = " + number(h->weight) + " (hybrid, d* = " + number(h->threshold) + " m)";
    }
    if (const auto* f = std::get_if<KhatibRepulsion>(&term)) {
      line += " · η = " + number(f->weight) + " (FIRAS, ρ₀ = " + number(f->influence) + " m)";
    }
    if (const auto* g = std::get_if<GeCuiRepulsion>(&term)) {
      line += " · η = " + number(g->weight) + " (Ge–Cui, ρ₀ = " + number(g->influence) +
              " m, n = " + number(g->exponent) + ")";
    }
    if (const auto* v = std::get_if<VortexTerm>(&term)) {
      line += " · vortex η = " + number(v->weight) + " (ρ₀ = " + number(v->influence) + " m)";
    }
    if (const auto* nf = std::get_if<NavigationFunction>(&term)) {
      line += " · navigation function (k = " + number(nf->k) + ")";
    }
  }
  if (input.settings.integrator == Integrator::rk4) line += " · RK4";
  return line + " · dt = " + number(input.settings.dt) + " s · " +
         std::to_string(input.settings.steps) + " steps";
}

double field_spacing(const FigureSpec& spec, const Workspace& workspace, int columns) {
  if (spec.field_spacing) return *spec.field_spacing;
  return std::max(workspace.x_max - workspace.x_min, workspace.y_max - workspace.y_min) / 40.0 *
         std::max(columns, 1);
}

std::string common_parameter_line(const std::vector<FigureRun>& runs) {
  auto items = [](const std::string& line) {
    std::vector<std::string> parts;
    const std::string separator = " · ";
    std::size_t start = 0;
    while (true) {
      const std::size_t end = line.find(separator, start);
      parts.push_back(line.substr(start, end - start));
      if (end == std::string::npos) return parts;
      start = end + separator.size();
    }
  };
  std::vector<std::vector<std::string>> lines;
  for (const FigureRun& run : runs) lines.push_back(items(parameter_line(*run.scenario)));
  std::string line;
  for (std::size_t i = 0; i < lines.front().size(); ++i) {
    std::string item = lines.front()[i];
    const std::size_t equals = item.find(" = ");
    const bool differs = std::any_of(lines.begin(), lines.end(), [&](const auto& other) {
      return i >= other.size() || other[i] != lines.front()[i];
    });
    if (differs && equals != std::string::npos) {
      // "β = 1" in one run, "β = 5" in another: "β ∈ {1, 5}".
      std::vector<std::string> values;
      for (const auto& other : lines) {
        const std::string value = i < other.size() ? other[i].substr(equals + 3) : "?";
        if (std::find(values.begin(), values.end(), value) == values.end()) values.push_back(value);
      }
      item = item.substr(0, equals) + " ∈ {";
      for (std::size_t v = 0; v < values.size(); ++v) item += (v ? ", " : "") + values[v];
      item += "}";
    }
    line += (line.empty() ? "" : " · ") + item;
  }
  return line;
}

Figure build_figure(const FigureSpec& spec, const std::vector<FigureRun>& runs) {
  assert(!runs.empty());
  const bool panels = runs.size() > 1 && spec.layout == VariationLayout::panels;
  const int columns = detail::panel_columns(spec, runs.size());
  const FigureBuilder builder(spec, columns);
  Figure figure;
  figure.width = spec.width * 72.0 / spec.dpi;
  figure.height = spec.height * 72.0 / spec.dpi;
  figure.title = spec.title.empty() ? runs.front().scenario->title : spec.title;
  if (spec.parameters) figure.subtitle = common_parameter_line(runs);
  figure.legend = spec.legend;
  if (!panels) {
    figure.panels.push_back(runs.size() == 1 ? single_run_axes(builder, runs.front())
                                             : overlay_axes(builder, runs));
    return figure;
  }
  figure.columns = columns;
  figure.panel_letters = true;
  for (const FigureRun& run : runs) {
    Axes axes = single_run_axes(builder, run);
    axes.title = run.label + ": " + std::string(outcome_label(run.result->outcome));
    figure.panels.push_back(std::move(axes));
  }
  return figure;
}

}  // namespace apfield
