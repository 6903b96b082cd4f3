#pragma once

#include <array>
#include <optional>
#include <string_view>

namespace apfield {

/// How a run ended.
enum class Outcome {
  reached,      ///< the run ended within the goal tolerance, and stayed there from its settle step
  stalled,      ///< it stopped moving far from the goal: a local minimum of the potential
  oscillating,  ///< it kept moving far from the goal but made no progress towards it
  max_steps,    ///< it ran every step and was still making progress
  collided,     ///< it stopped before the first step that would enter an obstacle
  diverged,     ///< it stopped before the first step that would make the state non-finite
};

/// Every outcome, in the enum's order: an outcome's value is its index here.
inline constexpr std::array<Outcome, 6> kOutcomes{Outcome::reached,     Outcome::stalled,
                                                  Outcome::oscillating, Outcome::max_steps,
                                                  Outcome::collided,    Outcome::diverged};

/// The outcome's name as scenario files, CSV and JSON spell it ("reached", "max_steps", ...).
std::string_view to_string(Outcome outcome);

/// The outcome in a reader's words, as legends and panel headings show it ("not reached in time").
std::string_view outcome_label(Outcome outcome);

/// The outcome named by `name`, or empty if no outcome has that name.
std::optional<Outcome> outcome_from_string(std::string_view name);

}  // namespace apfield
