#pragma once

#include <string>
#include <vector>

#include "apfield/core/result.h"
#include "apfield/figure/figure_builder.h"
#include "apfield/render3d/render3d.h"

namespace apfield::detail {

/// The 3D scene of a surface figure: log10 U over the workspace clamped at the cap, the path on
/// it (lifted a little, so that the surface it lies on does not hide it), start, goal and end
/// markers and obstacle rims.
/// Precondition: at least one run; the first is drawn.
Scene3d surface_scene(const FigureSpec& spec, const FigureRun& run);

/// A surface figure: the scene rendered offscreen, placed in a normal figure with title,
/// parameter line, colour bar and legend, its markers drawn over it as 2D marks (faded where the
/// surface hides them).
Result<Figure, std::string> build_surface_figure(const FigureSpec& spec,
                                                 const std::vector<FigureRun>& runs);

}  // namespace apfield::detail
