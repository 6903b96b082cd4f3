#pragma once

#include <string>

namespace apfield {

/// An sRGB colour with straight (not premultiplied) alpha, each channel in [0, 1].
struct Color {
  double red = 0.0;
  double green = 0.0;
  double blue = 0.0;
  double alpha = 1.0;
  bool operator==(const Color&) const = default;
};

/// Okabe and Ito's eight colours (2008), chosen to stay distinct under every common colour
/// vision deficiency.
namespace okabe_ito {
inline constexpr Color kBlack{0.0, 0.0, 0.0};
inline constexpr Color kOrange{0.902, 0.624, 0.0};           ///< #E69F00
inline constexpr Color kSkyBlue{0.337, 0.706, 0.914};        ///< #56B4E9
inline constexpr Color kBluishGreen{0.0, 0.620, 0.451};      ///< #009E73
inline constexpr Color kYellow{0.941, 0.894, 0.259};         ///< #F0E442
inline constexpr Color kBlue{0.0, 0.447, 0.698};             ///< #0072B2
inline constexpr Color kVermillion{0.835, 0.369, 0.0};       ///< #D55E00
inline constexpr Color kReddishPurple{0.800, 0.475, 0.655};  ///< #CC79A7
}  // namespace okabe_ito

/// The colours figures give the things they show, one definition each, for 2D and 3D figures alike.
namespace palette {
inline constexpr Color kPath{0.04, 0.24, 0.55};               ///< a lone trajectory on a map
inline constexpr Color kPathOnSurface{0.80, 0.08, 0.10};      ///< a trajectory over viridis in 3D
inline constexpr Color kObstacle{0.16, 0.16, 0.16};           ///< obstacle discs on a map
inline constexpr Color kObstacleRim{0.15, 0.15, 0.15};        ///< obstacle rims on a 3D surface
inline constexpr Color kArrow{0.50, 0.58, 0.70};              ///< field arrows on white
inline constexpr Color kArrowOnHeatmap{1.0, 1.0, 1.0, 0.75};  ///< field arrows over a heat map
inline constexpr Color kPoseEdge{0.05, 0.05, 0.05};           ///< the outline of a unicycle's pose
inline constexpr Color kPoseFill{1, 1, 1, 0.85};              ///< the inside of a unicycle's pose
inline constexpr Color kMarkHalo{1, 1, 1, 0.85};  ///< under a cross mark's strokes, on any ground
/// A map's occupied cells (its free cells are left transparent: the axes' white, or the heat map
/// drawn under them): the obstacle discs' near-black, so that walls, discs and polygons
/// read as one kind of thing.
inline constexpr Color kMapOccupied = kObstacle;
/// A map's unknown cells: a light grey that stays apart from white and from the occupied cells
/// in print, and from the basin map's light grey of runs out of time (0.9).
inline constexpr Color kMapUnknown{0.74, 0.74, 0.74};
/// The robot drawn to scale at its start and end: a light fill under a thin outline.
inline constexpr Color kRobotBodyFill{1.0, 1.0, 1.0, 0.55};
inline constexpr Color kRobotBodyEdge{0.05, 0.05, 0.05};
/// The band a robot of its size sweeps along its path, under the path's line: a light blue on
/// white, and a translucent white over a heat map, where blue would vanish into viridis.
inline constexpr Color kFootprint{0.35, 0.60, 0.90, 0.30};
inline constexpr Color kFootprintOnHeatmap{1.0, 1.0, 1.0, 0.40};
/// A basin map's cells where the robot does not fit: blank, the free cells' white.
inline constexpr Color kNoRoom{1.0, 1.0, 1.0};
}  // namespace palette

/// The colour written as "#rrggbb" (alpha left out), as HTML and SVG spell it.
std::string to_hex(const Color& color);

/// The perceptual colour maps apfield draws with.
enum class ColorMap {
  viridis,   ///< sequential: dark blue to yellow (matplotlib's)
  coolwarm,  ///< diverging: blue through grey to red (Moreland's)
};

/// The map's colour at t in [0, 1] (clamped), interpolated linearly between its 256 entries.
Color color_at(ColorMap map, double t);

}  // namespace apfield
