#include "apfield/core/outcome.h"

#include <cstddef>

namespace apfield {
namespace {

/// What an outcome is called: by the files apfield writes and reads, and by a reader.
struct OutcomeNames {
  std::string_view name;
  std::string_view label;
};

/// The one table of outcome names. A new outcome fails to compile here (-Wswitch) until it has
/// both; the name must never change once files spell it.
constexpr OutcomeNames names(Outcome outcome) {
  switch (outcome) {
    case Outcome::reached:
      return {"reached", "reached"};
    case Outcome::stalled:
      return {"stalled", "stalled"};
    case Outcome::oscillating:
      return {"oscillating", "oscillating"};
    case Outcome::max_steps:
      return {"max_steps", "not reached in time"};
    case Outcome::collided:
      return {"collided", "collided"};
    case Outcome::diverged:
      return {"diverged", "diverged"};
  }
  return {};
}

constexpr bool lists_every_outcome_in_order() {
  for (std::size_t i = 0; i < kOutcomes.size(); ++i) {
    if (kOutcomes[i] != static_cast<Outcome>(i)) return false;
  }
  return names(static_cast<Outcome>(kOutcomes.size())).name.empty();
}
static_assert(lists_every_outcome_in_order(), "kOutcomes must list every Outcome in enum order");

}  // namespace

std::string_view to_string(Outcome outcome) { return names(outcome).name; }

std::string_view outcome_label(Outcome outcome) { return names(outcome).label; }

std::optional<Outcome> outcome_from_string(std::string_view name) {
  for (Outcome outcome : kOutcomes) {
    if (names(outcome).name == name) return outcome;
  }
  return std::nullopt;
}

}  // namespace apfield
