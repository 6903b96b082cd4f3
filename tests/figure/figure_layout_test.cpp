#include "apfield/figure_layout.h"

#include <gtest/gtest.h>

namespace apfield {
namespace {

/// A stand-in for the font: 0.55 em per character, ascent 0.75 em, descent 0.25 em.
TextSize fake_measure(const std::string& text, double size) {
  return {0.55 * size * static_cast<double>(text.size()), 0.75 * size, 0.25 * size};
}

Axes workspace_axes() {
  Axes axes;
  axes.x = {0, 10, "x [m]"};
  axes.y = {0, 10, "y [m]"};
  return axes;
}

Figure single(Axes axes) {
  Figure figure{.width = 576, .height = 576, .title = "A title", .subtitle = "a parameter line"};
  figure.panels.push_back(std::move(axes));
  return figure;
}

Quiver full_quiver() {
  Quiver quiver{.length = 0.2, .label = "field"};
  for (int i = 0; i <= 40; ++i) {
    for (int j = 0; j <= 40; ++j) {
      quiver.positions.push_back({0.25 * i, 0.25 * j});
      quiver.directions.push_back({1, 0});
    }
  }
  return quiver;
}

const Rect kPage{0, 0, 576, 576};

void expect_inside_page(const FigureLayout& layout, const Rect& page) {
  for (const AxesLayout& panel : layout.panels) {
    EXPECT_TRUE(page.contains(panel.extent)) << panel.extent.x << " " << panel.extent.right();
    EXPECT_TRUE(panel.extent.contains(panel.frame));
    if (panel.colorbar) {
      EXPECT_TRUE(panel.extent.contains(*panel.colorbar));
    }
  }
  if (layout.legend) {
    EXPECT_TRUE(page.contains(*layout.legend));
  }
}

TEST(LayoutFigure, KeepsEveryLabelOnThePage) {
  const FigureLayout layout = layout_figure(single(workspace_axes()), fake_measure);
  expect_inside_page(layout, kPage);
  ASSERT_TRUE(layout.title_baseline.has_value());
  EXPECT_LT(*layout.subtitle_baseline, layout.panels[0].extent.y + 1e-9);
}

TEST(LayoutFigure, GivesEqualAspectFramesSquareDataUnits) {
  Axes axes = workspace_axes();
  axes.y = {0, 5, "y [m]"};
  const AxesLayout panel = layout_figure(single(axes), fake_measure).panels[0];
  EXPECT_NEAR(panel.frame.width / 10.0, panel.frame.height / 5.0, 1e-9);
}

TEST(LayoutFigure, WidensTheMarginForLongTickLabels) {
  Axes narrow = workspace_axes();
  Axes wide = workspace_axes();
  wide.y = {0, 100000, "y [m]"};
  wide.equal_aspect = narrow.equal_aspect = false;
  const AxesLayout a = layout_figure(single(narrow), fake_measure).panels[0];
  const AxesLayout b = layout_figure(single(wide), fake_measure).panels[0];
  EXPECT_GT(b.frame.x, a.frame.x + 10);
  expect_inside_page(layout_figure(single(wide), fake_measure), kPage);
}

TEST(LayoutFigure, PutsTheLegendInAnEmptyCorner) {
  Axes axes = workspace_axes();
  axes.layers.emplace_back(
      Path{.points = {{1, 1}, {9, 9}}, .stroke = {{0, 0, 1}, 2}, .label = "path"});
  axes.layers.emplace_back(Markers{.positions = {{9, 9}}, .label = "goal"});
  const Figure figure = single(axes);
  const FigureLayout layout = layout_figure(figure, fake_measure);
  ASSERT_TRUE(layout.legend.has_value());
  EXPECT_TRUE(layout.panels[0].frame.contains(*layout.legend));
  for (const Rect& area : occupied_areas(figure.panels[0], layout.panels[0])) {
    EXPECT_FALSE(layout.legend->intersects(area));
  }
  EXPECT_EQ(layout.legend_items.size(), 2u);
  EXPECT_EQ(layout.legend_items[0].label, "path");
}

TEST(LayoutFigure, MovesTheLegendOutsideWhenNoCornerIsFree) {
  Axes axes = workspace_axes();
  axes.layers.emplace_back(full_quiver());
  const FigureLayout layout = layout_figure(single(axes), fake_measure);
  ASSERT_TRUE(layout.legend.has_value());
  EXPECT_FALSE(layout.legend->intersects(layout.panels[0].frame));
  expect_inside_page(layout, kPage);
}

TEST(LayoutFigure, InsideMeansInsideEvenOverData) {
  Axes axes = workspace_axes();
  axes.layers.emplace_back(full_quiver());
  Figure figure = single(axes);
  figure.legend = LegendPlacement::inside;
  const FigureLayout layout = layout_figure(figure, fake_measure);
  EXPECT_TRUE(layout.panels[0].frame.contains(*layout.legend));
}

TEST(LegendItems, DrawLightArrowsVisiblyOnTheWhiteLegend) {
  Axes axes = workspace_axes();
  Quiver quiver = full_quiver();
  quiver.color = {1, 1, 1, 0.75};  // arrows over a heat map
  axes.layers.emplace_back(quiver);
  const std::vector<LegendItem> items = legend_items(single(axes));
  ASSERT_EQ(items.size(), 1u);
  EXPECT_LT(items[0].stroke.color.red, 0.6);
  EXPECT_EQ(items[0].stroke.color.alpha, 1.0);
}

TEST(LayoutFigure, NoneMeansNoLegend) {
  Axes axes = workspace_axes();
  axes.layers.emplace_back(full_quiver());
  Figure figure = single(axes);
  figure.legend = LegendPlacement::none;
  EXPECT_FALSE(layout_figure(figure, fake_measure).legend.has_value());
}

TEST(LayoutFigure, PanelsOfAGridNeverOverlap) {
  Figure figure{.width = 576, .height = 576, .title = "Panels", .columns = 2};
  for (int i = 0; i < 4; ++i) {
    Axes axes = workspace_axes();
    axes.title = "panel " + std::to_string(i);
    axes.layers.emplace_back(full_quiver());
    figure.panels.push_back(axes);
  }
  figure.panel_letters = true;
  const FigureLayout layout = layout_figure(figure, fake_measure);
  ASSERT_EQ(layout.panels.size(), 4u);
  expect_inside_page(layout, kPage);
  for (std::size_t i = 0; i < 4; ++i) {
    for (std::size_t j = i + 1; j < 4; ++j) {
      EXPECT_FALSE(layout.panels[i].extent.intersects(layout.panels[j].extent)) << i << j;
    }
    EXPECT_FALSE(layout.legend->intersects(layout.panels[i].extent));
  }
  EXPECT_EQ(layout.legend_items.size(), 1u);  // one legend for all panels
}

TEST(LayoutFigure, MakesRoomForAColorbar) {
  Axes axes = workspace_axes();
  axes.colorbar = ColorScale{ColorMap::viridis, -2.0, 3.0, "log₁₀ U"};
  const AxesLayout panel = layout_figure(single(axes), fake_measure).panels[0];
  ASSERT_TRUE(panel.colorbar.has_value());
  EXPECT_GT(panel.colorbar->x, panel.frame.right());
  EXPECT_TRUE(kPage.contains(panel.extent));
  EXPECT_GE(panel.colorbar_ticks.values.size(), 2u);
}

TEST(ToPage, MapsDataCornersToTheFrame) {
  AxesLayout layout;
  layout.frame = {10, 20, 100, 50};
  layout.x_min = 0;
  layout.x_max = 10;
  layout.y_min = 0;
  layout.y_max = 5;
  EXPECT_EQ(layout.to_page({0, 0}), Vec2(10, 70));
  EXPECT_EQ(layout.to_page({10, 5}), Vec2(110, 20));
  EXPECT_DOUBLE_EQ(layout.to_page_length(1.0), 10.0);
}

}  // namespace
}  // namespace apfield
