#pragma once

#include <string>

#include "canvas.h"

#include "apfield/figure/figure.h"
#include "apfield/figure/figure_layout.h"

namespace apfield::detail {

/// Draws a laid-out figure on `canvas`, whose coordinates are the figure's page in pt.
void draw_figure(Canvas& canvas, const Figure& figure, const FigureLayout& layout);

/// Draws one layer over a laid-out axes.
void draw_layer(Canvas& canvas, const Layer& layer, const AxesLayout& layout);

/// The panel letter and title above the frame: "(b) title", left-aligned with a letter, centred
/// without; shrunk to the panel's width when too long for it.
void draw_heading(Canvas& canvas, const std::string& title, const std::string& letter,
                  const AxesLayout& layout, double size);

/// "(a)" for panel 0, "(b)" for panel 1, ...
std::string panel_letter(std::size_t index);

/// Draws one line of text with its baseline at (x, y), rotated by `angle` rad about that point.
void draw_text(Canvas& canvas, const std::string& text, double size, double x, double y,
               Align align, const Color& color, double angle = 0.0);

}  // namespace apfield::detail
