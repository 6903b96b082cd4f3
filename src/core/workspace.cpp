#include "apfield/core/workspace.h"

namespace apfield {

bool contains(const Workspace& workspace, const Vec2& p) {
  return p.x() >= workspace.x_min && p.x() <= workspace.x_max && p.y() >= workspace.y_min &&
         p.y() <= workspace.y_max;
}

}  // namespace apfield
