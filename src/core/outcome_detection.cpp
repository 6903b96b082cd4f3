#include "apfield/core/outcome_detection.h"

namespace apfield {

OutcomeDecision decide_outcome(const OutcomeEvidence& evidence,
                               const SimulationSettings& settings) {
  if (evidence.stopped) return {*evidence.stopped, evidence.steps};
  if (evidence.final_distance <= settings.goal_tolerance) {
    return {Outcome::reached, evidence.settled_from};
  }
  const bool still_for_a_window = evidence.steps - evidence.still_from >= window_steps(settings);
  const bool still_at_a_minimum = evidence.still_from < evidence.steps &&
                                  evidence.final_gradient_norm <= settings.stall_gradient;
  if (still_for_a_window || still_at_a_minimum) return {Outcome::stalled, evidence.still_from};
  if (evidence.oscillating_from) return {Outcome::oscillating, *evidence.oscillating_from};
  return {Outcome::max_steps, evidence.steps};
}

}  // namespace apfield
