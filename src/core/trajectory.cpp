#include "apfield/core/trajectory.h"

namespace apfield {

double path_length(const Trajectory& trajectory) {
  double length = 0.0;
  for (std::size_t k = 1; k < trajectory.states.size(); ++k) {
    length += (trajectory.states[k].position - trajectory.states[k - 1].position).norm();
  }
  return length;
}

}  // namespace apfield
