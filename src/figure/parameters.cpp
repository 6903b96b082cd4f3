#include "apfield/figure/parameters.h"

#include <algorithm>
#include <cassert>

#include "apfield/core/number_format.h"
#include "apfield/core/overloaded.h"

namespace apfield {
namespace {

const std::string kAttractive = "potential.attractive";
const std::string kRepulsive = "potential.repulsive";
const std::string kVortex = "potential.vortex";

Parameter number(std::string symbol, double value, std::string unit, std::string key_path) {
  return {.symbol = std::move(symbol),
          .value = value,
          .unit = std::move(unit),
          .key_path = std::move(key_path)};
}

/// A gain of the unicycle's controller, whose unit the parameter line leaves to the reader.
Parameter gain(std::string symbol, double value, std::string key_path) {
  Parameter parameter = number(std::move(symbol), value, "1/s", std::move(key_path));
  parameter.unit_in_line = false;
  return parameter;
}

ParameterItem unicycle_item(const UnicycleRobot& unicycle) {
  ParameterItem item{.key_path = "robot",
                     .name = "unicycle",
                     .details = {gain("K₁", unicycle.speed_gain, "robot.gains.speed"),
                                 gain("K₂", unicycle.heading_gain, "robot.gains.heading")}};
  switch (unicycle.controller) {
    case UnicycleController::lab:
      break;
    case UnicycleController::saturated:
      item.last_note = "saturated";
      break;
    case UnicycleController::offset_point:
      item.details.push_back(number("ℓ", unicycle.offset, "m", "robot.offset"));
      item.details.back().name = "offset point";
      break;
  }
  return item;
}

ParameterItem robot_item(const Robot& robot) {
  return std::visit(overloaded{
                        [](const IntegratorRobot&) {
                          return ParameterItem{.key_path = "robot", .name = "single integrator"};
                        },
                        [](const UnicycleRobot& unicycle) { return unicycle_item(unicycle); },
                    },
                    robot);
}

ParameterItem term_item(const PotentialTerm& term) {
  return std::visit(
      overloaded{
          [](const QuadraticAttraction& q) {
            return ParameterItem{.key_path = kAttractive,
                                 .main = number("α", q.weight, "", kAttractive + ".weight")};
          },
          [](const ConicAttraction& c) {
            return ParameterItem{.key_path = kAttractive,
                                 .main = number("α", c.weight, "", kAttractive + ".weight"),
                                 .note = "conic"};
          },
          [](const InverseRepulsion& r) {
            return ParameterItem{.key_path = kRepulsive,
                                 .main = number("β", r.weight, "", kRepulsive + ".weight")};
          },
          [](const HybridAttraction& h) {
            return ParameterItem{
                .key_path = kAttractive,
                .main = number("ζ", h.weight, "", kAttractive + ".weight"),
                .note = "hybrid",
                .details = {number("d*", h.threshold, "m", kAttractive + ".threshold")}};
          },
          [](const KhatibRepulsion& f) {
            return ParameterItem{
                .key_path = kRepulsive,
                .main = number("η", f.weight, "", kRepulsive + ".weight"),
                .note = "FIRAS",
                .details = {number("ρ₀", f.influence, "m", kRepulsive + ".influence")}};
          },
          [](const GeCuiRepulsion& g) {
            return ParameterItem{
                .key_path = kRepulsive,
                .main = number("η", g.weight, "", kRepulsive + ".weight"),
                .note = "Ge–Cui",
                .details = {number("ρ₀", g.influence, "m", kRepulsive + ".influence"),
                            number("n", g.exponent, "", kRepulsive + ".exponent")}};
          },
          [](const VortexTerm& v) {
            Parameter weight = number("η", v.weight, "", kVortex + ".weight");
            weight.name = "vortex";
            return ParameterItem{
                .key_path = kVortex,
                .main = weight,
                .details = {number("ρ₀", v.influence, "m", kVortex + ".influence")}};
          },
          [](const NavigationFunction& nf) {
            return ParameterItem{.key_path = kAttractive,
                                 .name = "navigation function",
                                 .details = {number("k", nf.k, "", kAttractive + ".k")}};
          },
      },
      term);
}

std::string integrator_name(Integrator integrator) {
  switch (integrator) {
    case Integrator::euler:
      return "";
    case Integrator::rk4:
      return "RK4";
  }
  return "";
}

/// The parameters the line leaves out but an axis may name.
std::vector<Parameter> unlisted_parameters(const Scenario& scenario) {
  const SimulationInput& input = scenario.simulation;
  std::vector<Parameter> unlisted;
  if (std::holds_alternative<UnicycleRobot>(input.robot)) {
    unlisted.push_back(number("v₀", input.start.speed, "m/s", "robot.start.speed"));
    unlisted.push_back(number("θ₀", input.start.heading, "rad", "robot.start.heading"));
  }
  unlisted.push_back(
      number("goal tolerance", input.settings.goal_tolerance, "m", "simulation.goal_tolerance"));
  return unlisted;
}

std::string value_text(const Parameter& parameter) {
  return parameter.count ? std::to_string(static_cast<long long>(parameter.value))
                         : readable(parameter.value);
}

/// One number as the runs have it: "ρ₀ = 2 m", "η ∈ {1, 5, 20}", "{299, 600} steps".
std::string parameter_text(const std::vector<const Parameter*>& versions) {
  const Parameter& first = *versions.front();
  std::vector<std::string> values;
  for (const Parameter* version : versions) {
    const std::string value = value_text(*version);
    if (std::find(values.begin(), values.end(), value) == values.end()) values.push_back(value);
  }
  std::string value = values.front();
  if (values.size() > 1) {
    value = "{";
    for (std::size_t v = 0; v < values.size(); ++v) value += (v ? ", " : "") + values[v];
    value += "}";
  }
  if (first.count) return value + " " + first.symbol;
  const std::string unit = first.unit_in_line && !first.unit.empty() ? " " + first.unit : "";
  return parameter_label(first) + (values.size() > 1 ? " ∈ " : " = ") + value + unit;
}

bool alike(const Parameter& a, const Parameter& b) {
  return a.name == b.name && a.symbol == b.symbol && a.unit == b.unit && a.key_path == b.key_path &&
         a.count == b.count && a.unit_in_line == b.unit_in_line;
}

}  // namespace

std::vector<ParameterItem> parameter_items(const Scenario& scenario) {
  const SimulationInput& input = scenario.simulation;
  std::vector<ParameterItem> items{robot_item(input.robot)};
  for (const PotentialTerm& term : input.field.terms) items.push_back(term_item(term));
  const std::string integrator = integrator_name(input.settings.integrator);
  if (!integrator.empty()) {
    items.push_back({.key_path = "simulation.integrator", .name = integrator});
  }
  items.push_back(
      {.key_path = "simulation.dt", .main = number("dt", input.settings.dt, "s", "simulation.dt")});
  Parameter steps =
      number("steps", static_cast<double>(input.settings.steps), "", "simulation.steps");
  steps.count = true;
  items.push_back({.key_path = "simulation.steps", .main = steps});
  return items;
}

std::vector<Parameter> parameters(const Scenario& scenario) {
  std::vector<Parameter> all;
  for (const ParameterItem& item : parameter_items(scenario)) {
    if (item.main) all.push_back(*item.main);
    all.insert(all.end(), item.details.begin(), item.details.end());
  }
  for (const Parameter& parameter : unlisted_parameters(scenario)) all.push_back(parameter);
  return all;
}

std::optional<Parameter> parameter_at(const Scenario& scenario, std::string_view key_path) {
  for (const Parameter& parameter : parameters(scenario)) {
    if (parameter.key_path == key_path) return parameter;
  }
  return std::nullopt;
}

std::string parameter_label(const Parameter& parameter) {
  return parameter.name.empty() ? parameter.symbol : parameter.name + " " + parameter.symbol;
}

bool alike(const ParameterItem& a, const ParameterItem& b) {
  const auto same_numbers = [](const std::vector<Parameter>& x, const std::vector<Parameter>& y) {
    return std::equal(x.begin(), x.end(), y.begin(), y.end(),
                      [](const Parameter& p, const Parameter& q) { return alike(p, q); });
  };
  return a.key_path == b.key_path && a.name == b.name && a.note == b.note &&
         a.last_note == b.last_note && a.main.has_value() == b.main.has_value() &&
         (!a.main || alike(*a.main, *b.main)) && same_numbers(a.details, b.details);
}

std::string item_text(const std::vector<ParameterItem>& versions) {
  assert(!versions.empty());
  const ParameterItem& first = versions.front();
  const auto merged = [&](auto member) {
    std::vector<const Parameter*> parameter;
    for (const ParameterItem& version : versions) parameter.push_back(member(version));
    return parameter_text(parameter);
  };
  std::string text = first.name;
  if (first.main) {
    text += (text.empty() ? "" : " ") +
            merged([](const ParameterItem& version) { return &*version.main; });
  }
  std::vector<std::string> bracket;
  if (!first.note.empty()) bracket.push_back(first.note);
  for (std::size_t d = 0; d < first.details.size(); ++d) {
    bracket.push_back(merged([d](const ParameterItem& version) { return &version.details[d]; }));
  }
  if (!first.last_note.empty()) bracket.push_back(first.last_note);
  for (std::size_t b = 0; b < bracket.size(); ++b) {
    text += (b == 0 ? " (" : ", ") + bracket[b] + (b + 1 == bracket.size() ? ")" : "");
  }
  return text;
}

}  // namespace apfield
