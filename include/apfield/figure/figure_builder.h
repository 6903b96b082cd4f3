#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "apfield/core/critical_points.h"
#include "apfield/core/scenario.h"
#include "apfield/core/simulation.h"
#include "apfield/figure/figure.h"
#include "apfield/figure/figure_style.h"
#include "apfield/figure/image_format.h"

namespace apfield {

/// What a figure may show; scenario files name them in `figure.show`.
enum class FigureElement {
  field,      ///< the normalised -grad U as arrows
  potential,  ///< log U as a heat map
  contours,   ///< contour lines of log U
  obstacles,
  goal,
  start,  ///< the start position (the initial pose glyph too, for the unicycle with `pose`)
  end,    ///< the final position
  path,   ///< the trajectory
  pose,   ///< the unicycle's pose glyph at the start and end
  critical_points,  ///< the minima, saddles and maxima of U (core/critical_points.h)
  distance,         ///< the clearance from the robot's rim to the nearest obstacle, a heat map
                    ///< with contours
  footprint,        ///< the band the robot's disc sweeps along the path (robot.radius > 0)
};

/// How field arrows are coloured.
enum class FieldColoring { uniform, magnitude };

/// How trajectories are coloured.
enum class PathColoring { uniform, time, speed };

/// How a basin map colours its cells.
enum class BasinColoring {
  outcome,  ///< by how the run from the cell ended
  time,     ///< by the time the run took to reach the goal; other outcomes by category
};

/// How the runs of a varied parameter are shown.
enum class VariationLayout { overlay, panels };

/// A map seen from above (the lab's figures) or the potential as a surface in 3D.
enum class FigureKind { map, surface };

/// How a surface figure looks at U.
struct SurfaceView {
  double azimuth = -37.5;   ///< degrees, as MATLAB's view(az, el)
  double elevation = 30.0;  ///< degrees
  bool perspective = false;
  int resolution = 200;       ///< grid points a side of the mesh
  std::optional<double> cap;  ///< heights are log10 U clamped here; unset: the highest log10 U a
                              ///< twentieth of the workspace away from every obstacle
};

/// The unit of one side of `figure.size`.
enum class LengthUnit { px, in, mm, pt };

/// One side of `figure.size`: pixels at the figure's dpi, or a physical length.
struct Length {
  double value = 0.0;
  LengthUnit unit = LengthUnit::px;
};

/// A length in inches; pixels count at `dpi` pixels per inch.
double inches(const Length& length, double dpi);

/// The shape a figure's page takes when its file gives no size.
enum class PageShape {
  square,  ///< a map, a panel grid, a basin map, a lone metric plot
  wide,    ///< a sweep's metric plot beside its trajectories
  spread,  ///< a panel grid, a 3D view beside its colour bar and legend: two columns in print
};

/// The page a figure is drawn on: its size and raster resolution.
struct FigurePage {
  double width = 576.0;   ///< pt
  double height = 576.0;  ///< pt
  double dpi = 100.0;     ///< PNG pixels per inch; SVG and PDF are width by height pt
  /// The raster's width, px.
  double width_px() const { return width * dpi / 72.0; }
  /// The raster's height, px.
  double height_px() const { return height * dpi / 72.0; }
};

/// The numbers a `figure.vary` of plain numbers sets, one per run in the file's order.
struct VariedNumbers {
  std::string label;  ///< what a colour bar calls them: the parameter and its unit, "R [m]"
  std::vector<double> values;
};

/// The most overlaid runs a figure names one by one in its legend; more runs of a varied number
/// are coloured by their value, with a colour bar.
inline constexpr std::size_t kMaxLegendRuns = 8;

/// The `figure:` section of a scenario file, with its defaults.
struct FigureSpec {
  std::string title;                    ///< empty: the scenario's title
  std::string caption;                  ///< shown under the figure in the gallery and the report
  StyleName style = StyleName::screen;  ///< typography, marks, resolution, default page
  std::optional<std::array<Length, 2>> size;  ///< width, height; unset: the style's page
  std::optional<double> dpi;                  ///< raster pixels per inch; unset: the style's
  std::vector<ImageFormat> formats{ImageFormat::png};
  std::vector<FigureElement> show{FigureElement::field, FigureElement::obstacles,
                                  FigureElement::goal,  FigureElement::start,
                                  FigureElement::end,   FigureElement::path};
  std::optional<double> field_spacing;  ///< m between arrows (the lab's is 0.2); unset: about
                                        ///< 40 arrows across each panel
  FieldColoring field_coloring = FieldColoring::uniform;
  int contour_levels = 12;
  PathColoring path_coloring = PathColoring::uniform;
  BasinColoring basin_coloring = BasinColoring::outcome;  ///< set by the scenario file's
                                                          ///< basin.color
  LegendPlacement legend = LegendPlacement::automatic;
  bool parameters = true;  ///< the parameter line under the title
  VariationLayout layout = VariationLayout::overlay;
  FigureKind kind = FigureKind::map;
  SurfaceView view;                     ///< for kind surface
  int columns = 0;                      ///< panel grid columns; 0 picks a near-square grid
  bool axes = true;                     ///< the frame, ticks and axis labels; off for a diagram
  std::vector<Annotation> annotations;  ///< drawn over every panel's data
  std::optional<Inset> inset;           ///< a magnified view in every panel
  std::optional<VariedNumbers> varied_numbers;  ///< set when every `figure.vary` value is a number

  bool shows(FigureElement element) const;
  /// The style's row of kFigureStyles.
  const FigureStyle& look() const { return figure_style(style); }
  /// Raster pixels per inch: the file's, else the style's.
  double raster_dpi() const { return dpi.value_or(look().dpi); }
};

/// The page of a figure drawn from `spec`: its size, in physical units as they are, in pixels at
/// its dpi as the style reads them (PixelSize); without a size, the style's page for `shape`.
FigurePage figure_page(const FigureSpec& spec, PageShape shape);

/// One simulated run to draw: its label (empty for a lone run), scenario and result.
struct FigureRun {
  std::string label;
  const Scenario* scenario = nullptr;
  const SimulationResult* result = nullptr;
  /// U's critical points in `scenario`, when already found (the run's record needs them too);
  /// null: found where they are drawn.
  const std::vector<CriticalPoint>* critical_points = nullptr;
};

/// The critical points of U in the run's scenario: the run's own, or found now.
std::vector<CriticalPoint> critical_points_of(const FigureRun& run);

/// Builds the figure: one axes for a lone run or an overlay, a panel grid otherwise. Samples the
/// field itself. Precondition: at least one run.
Figure build_figure(const FigureSpec& spec, const std::vector<FigureRun>& runs);

/// "unicycle (K₁ = 1, K₂ = 10) · α = 1 · β = 20 · dt = 0.01 s · 299 steps".
std::string parameter_line(const Scenario& scenario);

/// The parameter line of several runs: a number that differs between them lists its values,
/// "η ∈ {1, 5, 20} (FIRAS, ρ₀ = 2 m)"; where they differ in a whole item (another repulsion, say),
/// it lists each version, "{β = 20 | η = 20 (FIRAS, ρ₀ = 2 m)}". Precondition: at least one run.
std::string common_parameter_line(const std::vector<FigureRun>& runs);

/// The field arrows' spacing for a panel of a figure with `columns` panel columns, m.
double field_spacing(const FigureSpec& spec, const Workspace& workspace, int columns);

}  // namespace apfield
