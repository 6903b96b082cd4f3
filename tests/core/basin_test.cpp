#include "apfield/core/basin.h"

#include <cstdlib>
#include <numbers>
#include <string>
#include <vector>

#include "support/lab_fixtures.h"
#include <gtest/gtest.h>

namespace apfield {
namespace {

TEST(ShardRange, CoversEveryCellOnceInOrder) {
  for (std::size_t total : {0u, 1u, 7u, 100u, 160000u}) {
    for (int count : {1, 2, 3, 7, 16}) {
      std::size_t next = 0;
      for (int index = 0; index < count; ++index) {
        const IndexRange range = shard_range(total, {index, count});
        EXPECT_EQ(range.begin, next) << total << " " << index << "/" << count;
        EXPECT_LE(range.size(), total / static_cast<std::size_t>(count) + 1);
        next = range.end;
      }
      EXPECT_EQ(next, total);
    }
  }
}

TEST(CellCenter, NumbersCellsRowByRowFromTheBottomLeft) {
  const Workspace w{0, 10, -5, 5};
  EXPECT_EQ(cell_center(w, 4, 0), Vec2(1.25, -3.75));
  EXPECT_EQ(cell_center(w, 4, 3), Vec2(8.75, -3.75));
  EXPECT_EQ(cell_center(w, 4, 4), Vec2(1.25, -1.25));
  EXPECT_EQ(cell_center(w, 4, 15), Vec2(8.75, 3.75));
}

TEST(CellCenter, IsTheDecimalOfTheExactCentre) {
  // Cell i of 2000 over [0, 10] is centred on (2i + 1) / 400 m: 0.0025, 0.0075, ..., 9.9975.
  const Workspace w{0, 10, 0, 10};
  for (std::size_t i = 0; i < 2000; ++i) {
    const std::string exact = std::to_string((2 * i + 1) / 400) + "." +
                              std::to_string(10000 + (2 * i + 1) % 400 * 25).substr(1);
    const Vec2 center = cell_center(w, 2000, i * 2001);
    EXPECT_EQ(center.x(), std::strtod(exact.c_str(), nullptr)) << exact;
    EXPECT_EQ(center.y(), center.x()) << exact;
  }
  EXPECT_EQ(cell_center(w, 400, 1).x(), 0.0375);  // 0.037500000000000006 the old way
}

TEST(IsWorse, RanksCollisionsFirstAndSlowArrivalsLast) {
  const auto run = [](Outcome outcome, int step) {
    return RunSummary{.outcome = outcome, .outcome_step = step};
  };
  const std::vector<Outcome> worst_first{Outcome::collided,  Outcome::diverged,
                                         Outcome::stalled,   Outcome::oscillating,
                                         Outcome::max_steps, Outcome::reached};
  for (std::size_t i = 0; i + 1 < worst_first.size(); ++i) {
    EXPECT_TRUE(is_worse(run(worst_first[i], 5), run(worst_first[i + 1], 5))) << i;
    EXPECT_FALSE(is_worse(run(worst_first[i + 1], 5), run(worst_first[i], 5))) << i;
  }
  EXPECT_TRUE(is_worse(run(Outcome::reached, 200), run(Outcome::reached, 100)));
}

TEST(BasinHeadings, AreTheScenariosOrEvenlySpaced) {
  Scenario scenario;
  scenario.simulation.start.heading = 0.5;
  EXPECT_EQ(basin_headings({}, scenario), std::vector<double>{0.5});
  EXPECT_EQ(basin_headings({.heading = 1.5}, scenario), std::vector<double>{1.5});
  const std::vector<double> four = basin_headings({.headings = 4}, scenario);
  ASSERT_EQ(four.size(), 4u);
  EXPECT_DOUBLE_EQ(four[0], -std::numbers::pi);
  EXPECT_DOUBLE_EQ(four[2], 0.0);
}

/// The worst case over headings is, cell by cell, the worst of the maps of each heading alone.
TEST(SimulateBasin, KeepsEachCellsWorstHeading) {
  Scenario scenario;
  scenario.workspace = {0, 10, 0, 10};
  scenario.simulation = testing::lab_unicycle_two_disc_obstacles();
  const BasinSpec worst{.grid = 12, .headings = 3};
  const auto combined = simulate_basin(scenario, worst, {0, 144});
  ASSERT_TRUE(combined);
  std::vector<std::vector<RunSummary>> single;
  for (double heading : basin_headings(worst, scenario)) {
    single.push_back(*simulate_basin(scenario, {.grid = 12, .heading = heading}, {0, 144}));
  }
  for (std::size_t c = 0; c < 144; ++c) {
    const RunSummary* expected = &single[0][c];
    for (const auto& map : single) {
      if (is_worse(map[c], *expected)) expected = &map[c];
    }
    EXPECT_EQ((*combined)[c].outcome, expected->outcome) << c;
    EXPECT_EQ((*combined)[c].metrics.path_length, expected->metrics.path_length) << c;
  }
}

TEST(SimulateBasin, ComputesOnlyTheShardsCells) {
  Scenario scenario;
  scenario.simulation = testing::lab_integrator_one_point_obstacle();
  const BasinSpec spec{.grid = 10};
  const auto whole = simulate_basin(scenario, spec, {0, 100});
  const auto part = simulate_basin(scenario, spec, shard_range(100, {1, 3}));
  ASSERT_TRUE(whole && part);
  const IndexRange range = shard_range(100, {1, 3});
  ASSERT_EQ(part->size(), range.size());
  for (std::size_t i = 0; i < part->size(); ++i) {
    EXPECT_EQ((*part)[i].metrics.path_length, (*whole)[range.begin + i].metrics.path_length);
  }
}

}  // namespace
}  // namespace apfield
