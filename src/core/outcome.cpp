#include "apfield/core/outcome.h"

#include <array>
#include <utility>

namespace apfield {
namespace {

constexpr std::array<std::pair<Outcome, std::string_view>, 6> kNames{{
    {Outcome::reached, "reached"},
    {Outcome::stalled, "stalled"},
    {Outcome::oscillating, "oscillating"},
    {Outcome::max_steps, "max_steps"},
    {Outcome::collided, "collided"},
    {Outcome::diverged, "diverged"},
}};

}  // namespace

std::string_view to_string(Outcome outcome) {
  for (const auto& [value, name] : kNames) {
    if (value == outcome) return name;
  }
  return "unknown";
}

std::optional<Outcome> outcome_from_string(std::string_view name) {
  for (const auto& [value, candidate] : kNames) {
    if (candidate == name) return value;
  }
  return std::nullopt;
}

}  // namespace apfield
