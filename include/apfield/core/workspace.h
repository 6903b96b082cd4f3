#pragma once

#include "apfield/core/vec2.h"

namespace apfield {

/// The rectangle the scenario lives in (the lab's `limits`), m.
struct Workspace {
  double x_min = 0.0;
  double x_max = 10.0;
  double y_min = 0.0;
  double y_max = 10.0;
};

/// True when p lies in the workspace, edges included.
bool contains(const Workspace& workspace, const Vec2& p);

}  // namespace apfield
