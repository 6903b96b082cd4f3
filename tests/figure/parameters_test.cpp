#include "apfield/figure/parameters.h"

#include <array>

#include "support/lab_fixtures.h"
#include <gtest/gtest.h>

namespace apfield {
namespace {

Scenario with_terms(std::vector<PotentialTerm> terms) {
  Scenario scenario{.simulation = testing::lab_integrator_one_point_obstacle()};
  scenario.simulation.field.terms = std::move(terms);
  return scenario;
}

/// What the parameter line says about one term, and how it names the term's main number.
struct TermCase {
  PotentialTerm term;
  std::string text;
  std::string key_path;
  std::string label;
};

/// One case per alternative of PotentialTerm, in its order: a new term fails to compile here
/// until it has one.
const std::array<TermCase, std::variant_size_v<PotentialTerm>> kTermCases{{
    {QuadraticAttraction{2}, "α = 2", "potential.attractive.weight", "α"},
    {ConicAttraction{2}, "α = 2 (conic)", "potential.attractive.weight", "α"},
    {InverseRepulsion{20}, "β = 20", "potential.repulsive.weight", "β"},
    {HybridAttraction{3, 1.5}, "ζ = 3 (hybrid, d* = 1.5 m)", "potential.attractive.weight", "ζ"},
    {KhatibRepulsion{20, 2}, "η = 20 (FIRAS, ρ₀ = 2 m)", "potential.repulsive.weight", "η"},
    {GeCuiRepulsion{20, 2, 3}, "η = 20 (Ge–Cui, ρ₀ = 2 m, n = 3)", "potential.repulsive.weight",
     "η"},
    {VortexTerm{2, 1.5}, "vortex η = 2 (ρ₀ = 1.5 m)", "potential.vortex.weight", "vortex η"},
    {NavigationFunction{4, {}}, "navigation function (k = 4)", "potential.attractive.k", "k"},
}};

TEST(Parameters, WriteEveryTermAsTheParameterLineDoes) {
  for (std::size_t i = 0; i < kTermCases.size(); ++i) {
    const TermCase& term = kTermCases[i];
    ASSERT_EQ(term.term.index(), i) << "the cases follow PotentialTerm's order";
    const Scenario scenario = with_terms({term.term});
    const std::vector<ParameterItem> items = parameter_items(scenario);
    ASSERT_EQ(items.size(), 4u) << term.text;  // robot, the term, dt, steps
    EXPECT_EQ(item_text({items[1]}), term.text);
    const std::optional<Parameter> main = parameter_at(scenario, term.key_path);
    ASSERT_TRUE(main.has_value()) << term.key_path;
    EXPECT_EQ(parameter_label(*main), term.label) << term.text;
  }
}

TEST(Parameters, NameEveryNumberOfATermByItsKey) {
  const Scenario ge_cui = with_terms({QuadraticAttraction{1}, GeCuiRepulsion{20, 2, 3}});
  EXPECT_EQ(parameter_at(ge_cui, "potential.repulsive.influence")->symbol, "ρ₀");
  EXPECT_EQ(parameter_at(ge_cui, "potential.repulsive.influence")->unit, "m");
  EXPECT_EQ(parameter_at(ge_cui, "potential.repulsive.exponent")->value, 3.0);
  EXPECT_EQ(parameter_at(ge_cui, "potential.attractive.weight")->symbol, "α");
  EXPECT_FALSE(parameter_at(ge_cui, "potential.repulsive.shape").has_value());
  EXPECT_FALSE(parameter_at(ge_cui, "potential.vortex.weight").has_value());
  const Scenario hybrid = with_terms({HybridAttraction{1, 1.5}});
  EXPECT_EQ(parameter_at(hybrid, "potential.attractive.threshold")->symbol, "d*");
}

TEST(Parameters, DescribeEachRobotAndController) {
  Scenario scenario{.simulation = testing::lab_unicycle_two_disc_obstacles()};
  auto& unicycle = std::get<UnicycleRobot>(scenario.simulation.robot);
  EXPECT_EQ(item_text({parameter_items(scenario).front()}), "unicycle (K₁ = 1, K₂ = 10)");
  unicycle.controller = UnicycleController::saturated;
  EXPECT_EQ(item_text({parameter_items(scenario).front()}),
            "unicycle (K₁ = 1, K₂ = 10, saturated)");
  unicycle.controller = UnicycleController::offset_point;
  unicycle.offset = 0.05;
  EXPECT_EQ(item_text({parameter_items(scenario).front()}),
            "unicycle (K₁ = 1, K₂ = 10, offset point ℓ = 0.05 m)");
  const std::optional<Parameter> gain = parameter_at(scenario, "robot.gains.speed");
  ASSERT_TRUE(gain.has_value());
  EXPECT_EQ(gain->symbol, "K₁");
  EXPECT_EQ(gain->unit, "1/s");  // which an axis states and the line leaves out
  EXPECT_EQ(parameter_label(*parameter_at(scenario, "robot.offset")), "offset point ℓ");
  EXPECT_EQ(parameter_at(scenario, "robot.start.heading")->symbol, "θ₀");
  EXPECT_EQ(parameter_at(scenario, "robot.start.speed")->unit, "m/s");

  const Scenario integrator{.simulation = testing::lab_integrator_one_point_obstacle()};
  EXPECT_EQ(item_text({parameter_items(integrator).front()}), "single integrator");
  EXPECT_FALSE(parameter_at(integrator, "robot.gains.speed").has_value());
  EXPECT_FALSE(parameter_at(integrator, "robot.start.heading").has_value());
}

TEST(Parameters, DescribeTheIntegrationAndItsSettings) {
  Scenario scenario{.simulation = testing::lab_integrator_one_point_obstacle()};
  scenario.simulation.settings.integrator = Integrator::rk4;
  scenario.simulation.settings.steps = 2'000'000;
  std::vector<std::string> texts;
  for (const ParameterItem& item : parameter_items(scenario)) texts.push_back(item_text({item}));
  EXPECT_EQ(texts, (std::vector<std::string>{"single integrator", "α = 1", "β = 1", "RK4",
                                             "dt = 0.01 s", "2000000 steps"}));
  EXPECT_EQ(parameter_at(scenario, "simulation.dt")->unit, "s");
  EXPECT_EQ(parameter_label(*parameter_at(scenario, "simulation.goal_tolerance")),
            "goal tolerance");
}

TEST(Parameters, ListTheValuesOfANumberThatDiffersBetweenRuns) {
  std::vector<ParameterItem> versions;
  for (double weight : {1.0, 5.0, 20.0, 5.0}) {
    versions.push_back(parameter_items(with_terms({KhatibRepulsion{weight, 2}}))[1]);
  }
  EXPECT_TRUE(alike(versions[0], versions[2]));
  EXPECT_EQ(item_text(versions), "η ∈ {1, 5, 20} (FIRAS, ρ₀ = 2 m)");
  std::vector<ParameterItem> steps;
  for (int count : {299, 600}) {
    Scenario scenario = with_terms({});
    scenario.simulation.settings.steps = count;
    steps.push_back(parameter_items(scenario).back());
  }
  EXPECT_EQ(item_text(steps), "{299, 600} steps");
}

TEST(Parameters, TermsOfOtherShapesAreNotAlike) {
  const auto repulsion = [](const PotentialTerm& term) {
    return parameter_items(with_terms({QuadraticAttraction{1}, term}))[2];
  };
  EXPECT_FALSE(alike(repulsion(InverseRepulsion{20}), repulsion(KhatibRepulsion{20, 2})));
  EXPECT_FALSE(alike(repulsion(KhatibRepulsion{20, 2}), repulsion(GeCuiRepulsion{20, 2, 2})));
  EXPECT_TRUE(alike(repulsion(KhatibRepulsion{20, 2}), repulsion(KhatibRepulsion{5, 1})));
}

}  // namespace
}  // namespace apfield
