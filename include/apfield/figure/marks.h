#pragma once

#include <array>
#include <string_view>

#include "apfield/core/critical_points.h"
#include "apfield/figure/color.h"
#include "apfield/figure/figure.h"

namespace apfield {

/// The points a figure marks with a glyph, in 2D maps, 3D views, animations and basin maps alike.
enum class Mark { start, goal, end, robot, local_minimum, saddle, local_maximum };

/// How a mark is drawn: each has a shape of its own, so that marks read apart in a greyscale
/// print, and an Okabe–Ito colour, so that they read apart under deuteranopia and protanopia.
struct MarkStyle {
  Mark mark;
  MarkerShape shape;
  Color fill;
  Color edge;              ///< outline, or the halo under a cross's strokes
  std::string_view label;  ///< legend entry
};

/// Every mark's style, one row each, in the order of `Mark`.
inline constexpr std::array kMarkStyles{
    MarkStyle{Mark::start, MarkerShape::circle, okabe_ito::kBlue, okabe_ito::kBlack, "start"},
    MarkStyle{Mark::goal, MarkerShape::star, okabe_ito::kBluishGreen, okabe_ito::kBlack, "goal"},
    MarkStyle{Mark::end, MarkerShape::square, okabe_ito::kVermillion, okabe_ito::kBlack, "end"},
    MarkStyle{Mark::robot, MarkerShape::triangle, okabe_ito::kReddishPurple, okabe_ito::kBlack,
              "robot"},
    MarkStyle{Mark::local_minimum, MarkerShape::triangle_down, okabe_ito::kYellow,
              okabe_ito::kBlack, "local minimum"},
    MarkStyle{Mark::saddle, MarkerShape::cross, okabe_ito::kOrange, okabe_ito::kBlack, "saddle"},
    MarkStyle{Mark::local_maximum, MarkerShape::diamond, okabe_ito::kSkyBlue, okabe_ito::kBlack,
              "local maximum"},
};

/// The mark of a critical point of U of this kind.
constexpr Mark critical_point_mark(CriticalKind kind) {
  switch (kind) {
    case CriticalKind::minimum:
      return Mark::local_minimum;
    case CriticalKind::saddle:
      return Mark::saddle;
    case CriticalKind::maximum:
      return Mark::local_maximum;
  }
  return Mark::local_minimum;
}

/// The style of one mark.
constexpr const MarkStyle& mark_style(Mark mark) {
  return kMarkStyles[static_cast<std::size_t>(mark)];
}

}  // namespace apfield
