#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>

#include "apfield/figure/figure.h"

namespace apfield {

/// The looks a figure can take: `figure.style` in a scenario file, `--style` on the command line.
enum class StyleName {
  screen,  ///< an 8 in square at 100 dpi: the figures as they have always looked
  paper,   ///< one journal column, 3.5 in wide, 8 pt text, 300 dpi
  slides,  ///< a 16:9 slide, 10 x 5.625 in, large text
};

/// A page size, pt.
struct PageSize {
  double width = 576.0;
  double height = 576.0;
};

/// How a `figure.size` given in pixels is read under a style.
enum class PixelSize {
  literal,  ///< pixels at the figure's dpi
  shape,    ///< its aspect only: the style's width for that aspect, the height to match
  ignored,  ///< the style's page whatever the pixels: a slide is always 16:9
};

/// Stroke widths and marker sizes, pt: what stays legible at the style's size.
struct MarkSizes {
  double path = 2.0;                             ///< a trajectory
  double outline = 1.4;                          ///< an overlaid run's dashed obstacle outline
  std::array<double, 2> outline_dash{4.0, 2.5};  ///< its on and off lengths
  double contour = 0.6;                          ///< a contour line of U
  double pose_edge = 1.1;                        ///< the robot's pose glyph
  double marker_edge = 0.8;                      ///< the outline of every mark, point obstacles
  double path_casing = 4.4;                      ///< the light stroke under a path over a heat map
  double start = 9.0;                            ///< glyph diameters
  double goal = 10.0;                            ///< the goal's star
  double goal_tolerance = 1.2;                   ///< the width of the ring of radius goal_tolerance
  double end = 7.5;
  double critical_point = 10.0;  ///< local minima, saddles and maxima of U
  double point_obstacle = 8.0;
  double series = 1.6;         ///< a sweep's metric line
  double series_marker = 6.0;  ///< its markers
  double run_marker = 7.0;     ///< a sweep's point in its run's colour, beside the trajectories
  double run_marker_edge = 0.6;
  double text = 8.5;              ///< labels drawn over a picture (a 3D view's rim labels)
  double annotation_line = 1.0;   ///< figure.annotations' lines and arrows
  double annotation_text = 11.0;  ///< their labels' normal script
  double arrows_across = 40.0;  ///< field arrows across a panel unless figure.field.spacing is set
};

/// One style: its name, typography, marks, resolution and default pages.
struct FigureStyle {
  StyleName name;
  std::string_view key;  ///< how files and the command line spell it
  Typography typography;
  MarkSizes marks;
  double dpi = 100.0;        ///< raster pixels per inch unless `figure.dpi` says otherwise
  PageSize page;             ///< a figure's page unless `figure.size` says otherwise
  PageSize wide_page;        ///< the page of a wide figure: a sweep beside its trajectories
  PageSize spread_page;      ///< the page of a panel grid or a 3D view beside its colour bar
                             ///< and legend: two columns in print
  double wide_aspect = 1.6;  ///< a pixel size at least this wide (width / height) takes
                             ///< wide_page's width under PixelSize::shape
  PixelSize pixel_size = PixelSize::literal;
};

/// Every style, one row each, in the order of `StyleName`.
inline constexpr std::array kFigureStyles{
    FigureStyle{.name = StyleName::screen,
                .key = "screen",
                .typography = {},
                .marks = {},
                .dpi = 100.0,
                .page = {576.0, 576.0},        // 8 x 8 in: 800 x 800 px
                .wide_page = {1080.0, 547.2},  // 15 x 7.6 in: 1500 x 760 px
                .spread_page = {576.0, 576.0},
                .pixel_size = PixelSize::literal},
    FigureStyle{.name = StyleName::paper,
                .key = "paper",
                .typography = {.title = 9.0,
                               .subtitle = 7.0,
                               .panel_title = 8.0,
                               .axis_label = 8.0,
                               .tick_label = 8.0,
                               .legend = 8.0},
                .marks = {.path = 1.0,
                          .outline = 0.8,
                          .outline_dash = {2.5, 1.5},
                          .contour = 0.4,
                          .pose_edge = 0.6,
                          .marker_edge = 0.5,
                          .path_casing = 2.4,
                          .start = 5.0,
                          .goal = 6.0,
                          .goal_tolerance = 0.7,
                          .end = 4.5,
                          .critical_point = 5.5,
                          .point_obstacle = 4.5,
                          .series = 1.0,
                          .series_marker = 4.0,
                          .run_marker = 4.5,
                          .run_marker_edge = 0.4,
                          .text = 6.5,
                          .annotation_line = 0.7,
                          .annotation_text = 8.0,
                          .arrows_across = 20.0},
                .dpi = 300.0,
                .page = {252.0, 288.0},         // 3.5 x 4 in: a column, the legend beneath
                .wide_page = {504.0, 255.6},    // 7 x 3.55 in: two columns
                .spread_page = {504.0, 504.0},  // 7 x 7 in: a 2 x 2 grid of 3 in maps
                .pixel_size = PixelSize::shape},
    FigureStyle{.name = StyleName::slides,
                .key = "slides",
                .typography = {.title = 20.0,
                               .subtitle = 12.0,
                               .panel_title = 15.0,
                               .axis_label = 15.0,
                               .tick_label = 13.0,
                               .legend = 13.0},
                .marks = {.path = 2.5,
                          .outline = 1.8,
                          .outline_dash = {5.0, 3.0},
                          .contour = 0.8,
                          .pose_edge = 1.4,
                          .marker_edge = 1.0,
                          .path_casing = 5.5,
                          .start = 11.0,
                          .goal = 13.0,
                          .goal_tolerance = 1.6,
                          .end = 9.0,
                          .critical_point = 12.0,
                          .point_obstacle = 10.0,
                          .series = 2.2,
                          .series_marker = 8.0,
                          .run_marker = 9.0,
                          .run_marker_edge = 0.8,
                          .text = 12.0,
                          .annotation_line = 1.6,
                          .annotation_text = 15.0},
                .dpi = 192.0,
                .page = {720.0, 405.0},  // 10 x 5.625 in
                .wide_page = {720.0, 405.0},
                .spread_page = {720.0, 405.0},
                .pixel_size = PixelSize::ignored},
};

/// The style named `name`.
constexpr const FigureStyle& figure_style(StyleName name) {
  return kFigureStyles[static_cast<std::size_t>(name)];
}

/// The style spelled `key` ("paper"), or nothing when no style is.
std::optional<StyleName> style_named(std::string_view key);

/// The styles' keys, "screen, paper, slides", for messages and help.
std::string style_keys();

}  // namespace apfield
