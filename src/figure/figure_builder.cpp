#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "figure_parts.h"

#include "apfield/core/outcome.h"
#include "apfield/figure/parameters.h"

namespace apfield {
namespace {

using detail::FigureBuilder;
using detail::same_obstacles;
using palette::kPath;

/// Where an item sits in the runs' parameter lines: the part of the scenario it describes, and
/// which of the items of that part (a scenario built in code may hold two terms of one kind).
struct ItemSlot {
  std::string key_path;
  int occurrence = 0;
  bool operator==(const ItemSlot&) const = default;
};

std::vector<ItemSlot> slots_of(const std::vector<ParameterItem>& items) {
  std::vector<ItemSlot> slots;
  for (const ParameterItem& item : items) {
    const auto earlier = std::count_if(slots.begin(), slots.end(), [&](const ItemSlot& slot) {
      return slot.key_path == item.key_path;
    });
    slots.push_back({item.key_path, static_cast<int>(earlier)});
  }
  return slots;
}

/// The slots of every run, each once, in the order of the lines: a slot only some runs have comes
/// after the one it follows in them.
std::vector<ItemSlot> common_slots(const std::vector<std::vector<ParameterItem>>& items) {
  std::vector<ItemSlot> common;
  for (const std::vector<ParameterItem>& run : items) {
    auto next = common.begin();
    for (const ItemSlot& slot : slots_of(run)) {
      const auto found = std::find(common.begin(), common.end(), slot);
      next = std::next(found != common.end() ? found : common.insert(next, slot));
    }
  }
  return common;
}

/// The item in `slot` as every run has it: its numbers' values listed where they differ,
/// "η ∈ {1, 5, 20} (FIRAS, ρ₀ = 2 m)"; where the runs have different items there, or only some
/// have one, each version in turn, "{β = 20 | η = 20 (FIRAS, ρ₀ = 2 m)}".
std::string common_item_text(const std::vector<std::vector<ParameterItem>>& items,
                             const ItemSlot& slot) {
  std::vector<std::optional<ParameterItem>> versions;
  for (const std::vector<ParameterItem>& run : items) {
    const std::vector<ItemSlot> slots = slots_of(run);
    const auto found = std::find(slots.begin(), slots.end(), slot);
    versions.push_back(found != slots.end()
                           ? std::optional(run[static_cast<std::size_t>(found - slots.begin())])
                           : std::nullopt);
  }
  const auto alike_first = [&](const std::optional<ParameterItem>& version) {
    return version && versions.front() && alike(*version, *versions.front());
  };
  if (std::all_of(versions.begin(), versions.end(), alike_first)) {
    std::vector<ParameterItem> present;
    for (const auto& version : versions) present.push_back(*version);
    return item_text(present);
  }
  std::vector<std::string> texts;
  for (const auto& version : versions) {
    const std::string text = version ? item_text({*version}) : "none";
    if (std::find(texts.begin(), texts.end(), text) == texts.end()) texts.push_back(text);
  }
  std::string text = "{";
  for (std::size_t t = 0; t < texts.size(); ++t) text += (t ? " | " : "") + texts[t];
  return text + "}";
}

/// A scale's end in three significant digits: the bar's ticks give the finer values.
std::string scale_end(double value) {
  std::array<char, 32> text{};
  std::snprintf(text.data(), text.size(), "%.3g", value);
  return text.data();
}

/// The spec's annotations over the data, its inset, and whether the axes are drawn.
Axes with_overlays(const FigureSpec& spec, Axes axes) {
  if (!spec.annotations.empty()) {
    const MarkSizes& marks = spec.look().marks;
    axes.layers.emplace_back(Annotations{.items = spec.annotations,
                                         .line_width = marks.annotation_line,
                                         .text_size = marks.annotation_text});
  }
  axes.inset = spec.inset;
  axes.decorations = spec.axes;
  return axes;
}

Axes single_run_axes(const FigureBuilder& builder, const FigureRun& run) {
  Axes axes = builder.base_axes(*run.scenario);
  builder.add_background(axes, *run.scenario);
  builder.add_obstacles(axes, *run.scenario);
  builder.add_footprint(axes, run);
  builder.add_robot_bodies(axes, run);
  builder.add_path(axes, run, kPath, "trajectory", true);
  builder.add_poses(axes, run);
  builder.add_start(axes, *run.scenario);
  builder.add_goal(axes, *run.scenario);
  builder.add_end(axes, run, mark_style(Mark::end).fill);
  builder.add_critical_points(axes, run);
  builder.add_goal_tolerance(axes, *run.scenario);
  return axes;
}

/// The runs overlaid, run i in `colors[i]`.
Axes overlay_axes(const FigureBuilder& builder, const std::vector<FigureRun>& runs,
                  const std::vector<Color>& colors) {
  const Scenario& first = *runs.front().scenario;
  Axes axes = builder.base_axes(first);
  builder.add_background(axes, first);
  const bool shared_obstacles = same_obstacles(runs);
  if (shared_obstacles) builder.add_obstacles(axes, first);
  // Every band and body under every path, so that none hides another run's line.
  for (const FigureRun& run : runs) {
    builder.add_footprint(axes, run);
    builder.add_robot_bodies(axes, run);
  }
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const Color& color = colors[i];
    if (!shared_obstacles) builder.add_obstacle_outlines(axes, *runs[i].scenario, color);
    builder.add_path(axes, runs[i], color, runs[i].label, i == 0);
  }
  builder.add_start(axes, first);
  builder.add_goal(axes, first);
  // Each run's end in its own colour, so that a reader can tell which path ended where.
  for (std::size_t i = 0; i < runs.size(); ++i) {
    builder.add_end(axes, runs[i], colors[i]);
  }
  // Those of the field the background shows, the first run's.
  builder.add_critical_points(axes, runs.front());
  builder.add_goal_tolerance(axes, first);
  return axes;
}

/// The runs overlaid, coloured by series_color and named in the legend, or, for more numbers of a
/// `figure.vary` than a legend should list, by value through viridis, explained by a colour bar.
Axes varied_overlay_axes(const FigureSpec& spec, const FigureBuilder& builder,
                         std::vector<FigureRun> runs) {
  const std::optional<VariedNumbers>& numbers = spec.varied_numbers;
  if (runs.size() <= kMaxLegendRuns || !numbers || numbers->values.size() != runs.size()) {
    return overlay_axes(builder, runs, detail::series_colors(runs.size()));
  }
  const auto [low, high] = std::minmax_element(numbers->values.begin(), numbers->values.end());
  const ColorScale scale{ColorMap::viridis, *low, *high > *low ? *high : *low + 1.0,
                         numbers->label};
  std::vector<Color> colors;
  for (std::size_t r = 0; r < runs.size(); ++r) {
    colors.push_back(
        color_at(ColorMap::viridis, (numbers->values[r] - scale.min) / (scale.max - scale.min)));
    runs[r].label.clear();  // told apart by the colour bar, not by a legend entry each
  }
  Axes axes = overlay_axes(builder, runs, colors);
  axes.colorbar = scale;
  return axes;
}

}  // namespace

namespace detail {

Color series_color(std::size_t index, std::size_t count) {
  if (count <= 1) return kPath;
  // Okabe and Ito's colours, without the yellow that fades on white, in an order whose first few
  // differ most in lightness as well as hue; beyond them, viridis, which stays ordered and apart
  // for colour-blind readers too.
  static constexpr std::array kRunColors{okabe_ito::kBlue,          okabe_ito::kOrange,
                                         okabe_ito::kBluishGreen,   okabe_ito::kVermillion,
                                         okabe_ito::kReddishPurple, okabe_ito::kSkyBlue,
                                         okabe_ito::kBlack};
  if (count <= kRunColors.size()) return kRunColors[index];
  return color_at(ColorMap::viridis,
                  0.82 * static_cast<double>(index) / static_cast<double>(count - 1));
}

std::string clipped_label(const ColorScale& scale) {
  if (scale.clipped_low && scale.clipped_high) {
    return scale.label + " (clipped outside " + scale_end(scale.min) + " to " +
           scale_end(scale.max) + ")";
  }
  if (scale.clipped_low) return scale.label + " (clipped below " + scale_end(scale.min) + ")";
  if (scale.clipped_high) return scale.label + " (clipped above " + scale_end(scale.max) + ")";
  return scale.label;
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
  const auto first = static_cast<std::ptrdiff_t>(axes.layers.size());
  FigureBuilder(spec, 1).add_obstacles(axes, scenario);
  for (auto layer = axes.layers.begin() + first; layer != axes.layers.end(); ++layer) {
    const Stroke rim{{1, 1, 1}, spec.look().marks.marker_edge};
    if (auto* discs = std::get_if<Discs>(&*layer)) discs->edge = rim;
    if (auto* polygons = std::get_if<Lines>(&*layer)) polygons->stroke = rim;
  }
}

void add_goal_layer(const FigureSpec& spec, Axes& axes, const Scenario& scenario) {
  const FigureBuilder builder(spec, 1);
  builder.add_goal(axes, scenario);
  builder.add_goal_tolerance(axes, scenario);
}

std::vector<Color> series_colors(std::size_t count) {
  std::vector<Color> colors;
  for (std::size_t i = 0; i < count; ++i) colors.push_back(series_color(i, count));
  return colors;
}

Axes trajectories_axes(const FigureSpec& spec, const std::vector<FigureRun>& runs,
                       const std::vector<Color>& colors) {
  const FigureBuilder builder(spec, 1);
  return runs.size() == 1 ? single_run_axes(builder, runs.front())
                          : overlay_axes(builder, runs, colors);
}

}  // namespace detail

double inches(const Length& length, double dpi) {
  switch (length.unit) {
    case LengthUnit::px:
      return length.value / dpi;
    case LengthUnit::in:
      return length.value;
    case LengthUnit::mm:
      return length.value / 25.4;
    case LengthUnit::pt:
      return length.value / 72.0;
  }
  return length.value;  // not reached: the switch names every unit
}

/// A length in pt, computed as directly as its unit allows: pixels as `value * 72 / dpi`, the
/// expression the screen figures have always been sized by, points as they are.
double points(const Length& length, double dpi) {
  switch (length.unit) {
    case LengthUnit::px:
      return length.value * 72.0 / dpi;
    case LengthUnit::pt:
      return length.value;
    case LengthUnit::in:
    case LengthUnit::mm:
      return inches(length, dpi) * 72.0;
  }
  return length.value;  // not reached: the switch names every unit
}

FigurePage figure_page(const FigureSpec& spec, PageShape shape) {
  const FigureStyle& style = spec.look();
  const double dpi = spec.raster_dpi();
  const PageSize& default_page = shape == PageShape::wide     ? style.wide_page
                                 : shape == PageShape::spread ? style.spread_page
                                                              : style.page;
  FigurePage page{default_page.width, default_page.height, dpi};
  if (!spec.size) return page;
  const auto [width, height] = *spec.size;
  const bool pixels = width.unit == LengthUnit::px && height.unit == LengthUnit::px;
  if (!pixels || style.pixel_size == PixelSize::literal) {
    return {points(width, dpi), points(height, dpi), dpi};
  }
  switch (style.pixel_size) {
    case PixelSize::literal:
    case PixelSize::ignored:
      return page;
    case PixelSize::shape: {
      const double aspect = width.value / height.value;
      const double page_width = aspect >= style.wide_aspect || shape == PageShape::spread
                                    ? style.wide_page.width
                                    : style.page.width;
      // A tall shape stands no higher than the wide page is wide, narrowed to keep its aspect.
      const double tallest = style.wide_page.width;
      if (page_width / aspect > tallest) return {tallest * aspect, tallest, dpi};
      return {page_width, page_width / aspect, dpi};
    }
  }
  return page;  // not reached: the switch names every reading
}

bool FigureSpec::shows(FigureElement element) const {
  return std::find(show.begin(), show.end(), element) != show.end();
}

std::string parameter_line(const Scenario& scenario) {
  std::string line;
  for (const ParameterItem& item : parameter_items(scenario)) {
    line += (line.empty() ? "" : " · ") + item_text({item});
  }
  return line;
}

double field_spacing(const FigureSpec& spec, const Workspace& workspace, int columns) {
  if (spec.field_spacing) return *spec.field_spacing;
  return std::max(workspace.x_max - workspace.x_min, workspace.y_max - workspace.y_min) /
         spec.look().marks.arrows_across * std::max(columns, 1);
}

std::string common_parameter_line(const std::vector<FigureRun>& runs) {
  std::vector<std::vector<ParameterItem>> items;
  for (const FigureRun& run : runs) items.push_back(parameter_items(*run.scenario));
  std::string line;
  for (const ItemSlot& slot : common_slots(items)) {
    line += (line.empty() ? "" : " · ") + common_item_text(items, slot);
  }
  return line;
}

std::vector<CriticalPoint> critical_points_of(const FigureRun& run) {
  if (run.critical_points != nullptr) return *run.critical_points;
  return find_critical_points(run.scenario->simulation.field, run.scenario->workspace);
}

Figure build_figure(const FigureSpec& spec, const std::vector<FigureRun>& runs) {
  assert(!runs.empty());
  const bool panels = runs.size() > 1 && spec.layout == VariationLayout::panels;
  const int columns = detail::panel_columns(spec, runs.size());
  const FigureBuilder builder(spec, columns);
  Figure figure;
  const FigurePage page = figure_page(spec, panels ? PageShape::spread : PageShape::square);
  figure.width = page.width;
  figure.height = page.height;
  figure.typography = spec.look().typography;
  figure.title = spec.title.empty() ? runs.front().scenario->title : spec.title;
  if (spec.parameters) figure.subtitle = common_parameter_line(runs);
  figure.legend = spec.legend;
  if (!panels) {
    figure.panels.push_back(with_overlays(spec, runs.size() == 1
                                                    ? single_run_axes(builder, runs.front())
                                                    : varied_overlay_axes(spec, builder, runs)));
    return figure;
  }
  figure.columns = columns;
  figure.panel_letters = true;
  for (const FigureRun& run : runs) {
    Axes axes = with_overlays(spec, single_run_axes(builder, run));
    axes.title = run.label + ": " + std::string(outcome_label(run.result->outcome));
    figure.panels.push_back(std::move(axes));
  }
  return figure;
}

}  // namespace apfield
