#include "apfield/figure/figure_layout.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <utility>

#include "support/fake_text.h"
#include <gtest/gtest.h>

namespace apfield {
namespace {

using testing::fake_measure;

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

TEST(ColorbarLabelLines, BreakALabelLongerThanTheBarBeforeItsClippingNote) {
  const std::string label = "time to reach the goal [s] (clipped above 2.78)";
  const double length = fake_measure(label, 8.0).width;
  EXPECT_EQ(colorbar_label_lines(label, 8.0, length, fake_measure),
            std::vector<std::string>{label});
  EXPECT_EQ(colorbar_label_lines(label, 8.0, length - 1.0, fake_measure),
            (std::vector<std::string>{"time to reach the goal [s]", "(clipped above 2.78)"}));
  EXPECT_EQ(colorbar_label_lines("one two three four", 8.0, 10.0, fake_measure),
            (std::vector<std::string>{"one two", "three four"}));
  EXPECT_TRUE(colorbar_label_lines("", 8.0, 10.0, fake_measure).empty());
}

// A label broken in two takes the room of two lines beside the bar, and stays on the page.
TEST(LayoutFigure, GivesATwoLineColourBarLabelTheRoomOfTwoLines) {
  Axes short_label = workspace_axes();
  short_label.colorbar = ColorScale{ColorMap::viridis, 0.0, 1.0, "t [s]"};
  Axes long_label = short_label;
  long_label.colorbar->label =
      "time to reach the goal [s], a label far longer than any bar is "
      "tall on this page (clipped above 2.78)";
  const AxesLayout a = layout_figure(single(short_label), fake_measure).panels[0];
  const FigureLayout b = layout_figure(single(long_label), fake_measure);
  EXPECT_EQ(a.colorbar_label.size(), 1u);
  ASSERT_EQ(b.panels[0].colorbar_label.size(), 2u);
  EXPECT_GT(b.panels[0].extent.right() - b.panels[0].colorbar->right(),
            a.extent.right() - a.colorbar->right());
  expect_inside_page(b, kPage);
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
  for (const Rect& area : occupied_areas(figure.panels[0], layout.panels[0], fake_measure)) {
    EXPECT_FALSE(layout.legend->intersects(area));
  }
  EXPECT_EQ(layout.legend_items.size(), 2u);
  EXPECT_EQ(layout.legend_items[0].label, "path");
}

TEST(LayoutFigure, PutsAnInsetInItsCornerJoinedToTheRegionItMagnifies) {
  Axes axes = workspace_axes();
  axes.inset = Inset{5, 7, 5, 6, Corner::upper_left};
  const AxesLayout panel = layout_figure(single(axes), fake_measure).panels[0];
  ASSERT_TRUE(panel.inset.has_value());
  const InsetLayout& inset = *panel.inset;
  EXPECT_TRUE(panel.frame.contains(inset.box));
  EXPECT_LT(inset.box.x - panel.frame.x, 10.0);
  EXPECT_LT(inset.box.y - panel.frame.y, 10.0);
  EXPECT_NEAR(inset.outline.x, panel.to_page({5, 6}).x(), 1e-9);
  EXPECT_NEAR(inset.outline.y, panel.to_page({5, 6}).y(), 1e-9);
  EXPECT_NEAR(inset.outline.right(), panel.to_page({7, 5}).x(), 1e-9);
  EXPECT_NEAR(inset.outline.bottom(), panel.to_page({7, 5}).y(), 1e-9);
  // The same aspect: one magnification along both axes.
  EXPECT_NEAR(inset.box.width / inset.box.height, 2.0, 1e-9);
  EXPECT_NEAR(inset_magnification(panel), inset.box.width / inset.outline.width, 1e-12);
  EXPECT_GT(inset_magnification(panel), 1.5);
  // Up and to the left: the outline's top right and bottom left corners join the box's.
  ASSERT_EQ(inset.connectors.size(), 2u);
  EXPECT_EQ(inset.connectors[0].first, Vec2(inset.outline.x, inset.outline.bottom()));
  EXPECT_EQ(inset.connectors[0].second, Vec2(inset.box.x, inset.box.bottom()));
  EXPECT_EQ(inset.connectors[1].first, Vec2(inset.outline.right(), inset.outline.y));
  EXPECT_EQ(inset.connectors[1].second, Vec2(inset.box.right(), inset.box.y));
  const AxesLayout view = inset_view(panel);
  EXPECT_NEAR(view.to_page({5, 6}).x(), inset.box.x, 1e-9);
  EXPECT_NEAR(view.to_page({7, 5}).y(), inset.box.bottom(), 1e-9);
}

TEST(LayoutFigure, KeepsTheLegendOffAnInsetAndAnnotations) {
  Axes axes = workspace_axes();
  axes.layers.emplace_back(Markers{.positions = {{5, 5}}, .label = "goal"});
  axes.inset = Inset{4.5, 5.5, 4.5, 5.5, Corner::upper_right};
  axes.layers.emplace_back(Annotations{
      .items = {{.shape = AnnotationText{{1.5, 9.5}}, .label = {{"a note", Script::normal}}}}});
  const Figure figure = single(axes);
  const FigureLayout layout = layout_figure(figure, fake_measure);
  ASSERT_TRUE(layout.legend.has_value());
  ASSERT_TRUE(layout.panels[0].inset.has_value());
  EXPECT_FALSE(layout.legend->intersects(layout.panels[0].inset->box));
  const std::vector<Rect> areas = occupied_areas(figure.panels[0], layout.panels[0], fake_measure);
  EXPECT_TRUE(std::any_of(areas.begin(), areas.end(), [&](const Rect& area) {
    return area.contains(layout.panels[0].inset->box);
  }));
  for (const Rect& area : areas) EXPECT_FALSE(layout.legend->intersects(area));
  // Top right and top left are taken: the legend goes to the bottom right.
  EXPECT_GT(layout.legend->y, layout.panels[0].frame.y + layout.panels[0].frame.height / 2);
  EXPECT_GT(layout.legend->x, layout.panels[0].frame.x + layout.panels[0].frame.width / 2);
}

TEST(InsetLayers, KeepArrowsAndPinnedGlyphsTheirPageSize) {
  Lines glyph{.polylines = {{{1, 1}, {3, 1}, {1, 3}}}, .closed = true, .pivots = {{1, 1}}};
  Lines contour{.polylines = {{{1, 1}, {3, 1}}}};
  const std::vector<Layer> layers =
      inset_layers({full_quiver(), glyph, contour, Markers{.size = 8}}, 4.0);
  ASSERT_EQ(layers.size(), 4u);
  EXPECT_DOUBLE_EQ(std::get<Quiver>(layers[0]).length, 0.05);
  EXPECT_EQ(std::get<Lines>(layers[1]).polylines[0],
            (std::vector<Vec2>{{1, 1}, {1.5, 1}, {1, 1.5}}));
  EXPECT_EQ(std::get<Lines>(layers[2]).polylines, contour.polylines);
  EXPECT_EQ(std::get<Markers>(layers[3]).size, 8.0);
}

TEST(LayoutFigure, MovesTheLegendOutsideWhenNoCornerIsFree) {
  Axes axes = workspace_axes();
  axes.layers.emplace_back(full_quiver());
  const FigureLayout layout = layout_figure(single(axes), fake_measure);
  ASSERT_TRUE(layout.legend.has_value());
  EXPECT_FALSE(layout.legend->intersects(layout.panels[0].frame));
  expect_inside_page(layout, kPage);
}

/// A workspace full of field arrows, so that its legend goes outside, with `entries` more
/// labelled markers: the legend's rows grow with them.
Figure figure_with_legend_entries(int entries) {
  Axes axes = workspace_axes();
  axes.layers.emplace_back(full_quiver());
  for (int i = 0; i < entries; ++i) {
    axes.layers.emplace_back(
        Markers{.positions = {{0.1 * i, 1}}, .label = "entry " + std::to_string(i)});
  }
  return single(axes);
}

TEST(LayoutFigure, GivesTheSameFrameAndLegendAnchorWhateverTheLegendHolds) {
  const FigureLayout one_row = layout_figure(figure_with_legend_entries(0), fake_measure);
  ASSERT_TRUE(one_row.legend.has_value());
  const Rect frame = one_row.panels[0].frame;
  const Vec2 anchor{one_row.legend->x + one_row.legend->width / 2, one_row.legend->y};
  double previous_height = one_row.legend->height;
  // 1, 2, 3 and 4 rows of seven columns (with the field's entry): each column is as wide as its
  // own labels.
  for (const int entries : {7, 14, 21}) {
    const FigureLayout layout = layout_figure(figure_with_legend_entries(entries), fake_measure);
    ASSERT_TRUE(layout.legend.has_value());
    EXPECT_GT(layout.legend->height, previous_height + 1) << entries << ": one row more";
    previous_height = layout.legend->height;
    const Rect& f = layout.panels[0].frame;
    EXPECT_DOUBLE_EQ(f.x, frame.x) << entries;
    EXPECT_DOUBLE_EQ(f.y, frame.y) << entries;
    EXPECT_DOUBLE_EQ(f.width, frame.width) << entries;
    EXPECT_DOUBLE_EQ(f.height, frame.height) << entries;
    // Centred under the frame, unless it takes so many columns that centring would run it off
    // the page: then it ends at the page's margin.
    const double centre = layout.legend->x + layout.legend->width / 2;
    if (centre != anchor.x()) {
      EXPECT_DOUBLE_EQ(layout.legend->right(), kPage.right() - Spacing{}.page_padding) << entries;
    }
    EXPECT_DOUBLE_EQ(layout.legend->y, anchor.y()) << entries;
    EXPECT_FALSE(layout.legend->intersects(layout.panels[0].extent));
    expect_inside_page(layout, kPage);
  }
}

TEST(LayoutFigure, GivesTheSameFrameHeightWithAndWithoutAColorbar) {
  Figure with_bar = figure_with_legend_entries(3);
  with_bar.panels[0].colorbar = ColorScale{ColorMap::viridis, -2.0, 3.0, "log₁₀ U"};
  const AxesLayout bar = layout_figure(with_bar, fake_measure).panels[0];
  const AxesLayout plain = layout_figure(figure_with_legend_entries(3), fake_measure).panels[0];
  EXPECT_DOUBLE_EQ(bar.frame.height, plain.frame.height);
  EXPECT_DOUBLE_EQ(bar.frame.y, plain.frame.y);
}

TEST(LayoutFigure, GivesALegendTooTallForItsBandTheRoomItNeeds) {
  const FigureLayout reserved = layout_figure(figure_with_legend_entries(18), fake_measure);
  for (const double page : {576.0, 320.0}) {
    Figure figure = figure_with_legend_entries(40);  // seven rows
    figure.width = figure.height = page;
    const FigureLayout layout = layout_figure(figure, fake_measure);
    ASSERT_TRUE(layout.legend.has_value());
    EXPECT_FALSE(layout.legend->intersects(layout.panels[0].extent)) << page;
    expect_inside_page(layout, {0, 0, page, page});
  }
  const FigureLayout grown = layout_figure(figure_with_legend_entries(40), fake_measure);
  EXPECT_LT(grown.panels[0].frame.height, reserved.panels[0].frame.height);
}

TEST(LayoutFigure, GivesEveryStyleTheSameFramesWhateverTheLegendHolds) {
  for (const Typography type : {Typography{},
                                Typography{.title = 9,
                                .subtitle = 7,
                                .panel_title = 8,
                                .axis_label = 8,
                                .tick_label = 8,
                                .legend = 8},
                                Typography{.title = 20,
                                .subtitle = 12,
                                .panel_title = 15,
                                .axis_label = 15,
                                .tick_label = 13,
                                .legend = 13}}) {
    for (const auto& [width, height] : {std::pair{576.0, 576.0}, std::pair{720.0, 405.0}}) {
      std::optional<Rect> frame;
      for (const int entries : {0, 2, 4}) {
        Figure figure = figure_with_legend_entries(entries);
        figure.width = width;
        figure.height = height;
        figure.typography = type;
        const FigureLayout layout = layout_figure(figure, fake_measure);
        if (!frame) frame = layout.panels[0].frame;
        EXPECT_DOUBLE_EQ(layout.panels[0].frame.width, frame->width) << type.legend << width;
        EXPECT_DOUBLE_EQ(layout.panels[0].frame.x, frame->x) << type.legend << width;
        EXPECT_DOUBLE_EQ(layout.panels[0].frame.y, frame->y) << type.legend << width;
        EXPECT_FALSE(layout.legend->intersects(layout.panels[0].extent));
        expect_inside_page(layout, {0, 0, width, height});
      }
    }
  }
}

TEST(LayoutFigure, KeepsTheFrameWhereItIsUnderATitleSetSmallerToFit) {
  Figure long_title = figure_with_legend_entries(2);
  long_title.title = std::string(200, 'x');
  const FigureLayout shrunk = layout_figure(long_title, fake_measure);
  EXPECT_LT(shrunk.typography.title, long_title.typography.title);
  const FigureLayout plain = layout_figure(figure_with_legend_entries(2), fake_measure);
  EXPECT_DOUBLE_EQ(shrunk.panels[0].frame.y, plain.panels[0].frame.y);
  EXPECT_DOUBLE_EQ(*shrunk.subtitle_baseline, *plain.subtitle_baseline);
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

// --- category maps and series --------------------------------------------------------------

const Color kRed{0.9, 0.1, 0.1};
const Color kBlue{0.1, 0.2, 0.9};

/// A 4 x 3 map over [2, 6] x [2, 5] using categories 0 and 3, with an empty and a stray cell.
CategoryMap basin_map() {
  CategoryMap map{.origin = {2.5, 2.5}, .spacing = 1, .columns = 4, .rows = 3};
  map.cells = {0, 0, 3, 3, 0, kNoCategory, 3, 2, 0, 0, 9, 3};
  map.categories = {{kRed, "reaches the goal"},
                    {kBlue, "never used"},
                    {{0.5, 0.5, 0.5}, ""},
                    {{0.2, 0.7, 0.3}, "stalls"}};
  return map;
}

/// Axes for a metric against a parameter: no equal aspect, ranges far from a workspace's.
Axes metric_axes() {
  Axes axes;
  axes.x = {1, 20, "β/α"};
  axes.y = {0, 30, "path length [m]"};
  axes.equal_aspect = false;
  return axes;
}

double lightness(const Color& c) { return 0.2126 * c.red + 0.7152 * c.green + 0.0722 * c.blue; }

TEST(LegendItems, GiveAPatchForEachUsedLabelledCategory) {
  Axes axes = workspace_axes();
  axes.layers.emplace_back(basin_map());
  const std::vector<LegendItem> items = legend_items(single(axes));
  ASSERT_EQ(items.size(), 2u);  // not the unused one, not the unlabelled one
  EXPECT_EQ(items[0].label, "reaches the goal");
  EXPECT_EQ(items[1].label, "stalls");
  for (const LegendItem& item : items) EXPECT_EQ(item.symbol, LegendSymbol::patch);
  EXPECT_EQ(items[0].fill, kRed);
  EXPECT_LT(lightness(items[0].stroke.color), lightness(kRed));  // a darker edge
  EXPECT_GT(items[0].stroke.width, 0.0);
  EXPECT_LE(items[0].stroke.width, 1.0);
}

TEST(LegendItems, ShowASeriesAsItsLineWithItsMarker) {
  Axes axes = metric_axes();
  axes.layers.emplace_back(Markers{.positions = {{2, 2}}, .label = "reference"});
  Series dashed{.points = {{1, 10}, {20, 12}},
                .stroke = {kBlue, 1.5},
                .marker = MarkerShape::square,
                .marker_size = 20,
                .label = "integrator"};
  Series hollow{.points = {{1, 15}, {20, 17}}, .stroke = {kRed, 1.5}, .label = "unicycle"};
  dashed.stroke.dash = {4, 2};  // set apart: GCC 12 misreads the nested initialiser's vector
  hollow.marker_fill = Color{1, 1, 1};
  axes.layers.emplace_back(std::move(dashed));
  axes.layers.emplace_back(std::move(hollow));
  const std::vector<LegendItem> items = legend_items(single(axes));
  ASSERT_EQ(items.size(), 3u);
  EXPECT_EQ(items[0].label, "integrator");  // the data before the markers around it
  EXPECT_EQ(items[0].symbol, LegendSymbol::series);
  EXPECT_EQ(items[0].stroke.color, kBlue);
  EXPECT_EQ(items[0].stroke.dash, (std::vector<double>{4, 2}));
  EXPECT_EQ(items[0].shape, MarkerShape::square);
  EXPECT_EQ(items[0].fill, kBlue);  // no marker fill: the line's colour
  EXPECT_EQ(items[0].marker_size, 12.0);
  EXPECT_EQ(items[1].label, "unicycle");
  EXPECT_EQ(items[1].fill, (Color{1, 1, 1}));
  EXPECT_EQ(items[1].marker_size, 6.0);
  EXPECT_EQ(items[2].label, "reference");
}

TEST(OccupiedAreas, ACategoryMapOccupiesItsGridWithinTheFrame) {
  Axes axes = workspace_axes();
  axes.layers.emplace_back(basin_map());
  CategoryMap overhanging = basin_map();
  overhanging.origin = {8.5, 8.5};  // [8, 12] x [8, 11]: partly outside the axes
  axes.layers.emplace_back(overhanging);
  const AxesLayout panel = layout_figure(single(axes), fake_measure).panels[0];
  const std::vector<Rect> areas = occupied_areas(axes, panel, fake_measure);
  ASSERT_EQ(areas.size(), 2u);
  const Vec2 top_left = panel.to_page({2, 5});
  const Vec2 bottom_right = panel.to_page({6, 2});
  EXPECT_NEAR(areas[0].x, top_left.x(), 1e-9);
  EXPECT_NEAR(areas[0].y, top_left.y(), 1e-9);
  EXPECT_NEAR(areas[0].right(), bottom_right.x(), 1e-9);
  EXPECT_NEAR(areas[0].bottom(), bottom_right.y(), 1e-9);
  EXPECT_TRUE(panel.frame.contains(areas[1]));
  EXPECT_NEAR(areas[1].x, panel.to_page({8, 0}).x(), 1e-9);
  EXPECT_NEAR(areas[1].right(), panel.frame.right(), 1e-9);
  EXPECT_NEAR(areas[1].y, panel.frame.y, 1e-9);
}

TEST(OccupiedAreas, ASeriesOccupiesItsSegmentsAndMarkersButNotItsGaps) {
  Axes axes = metric_axes();
  const double missing = std::nan("");
  axes.layers.emplace_back(Series{.points = {{2, 5}, {6, missing}, {10, 25}, {14, 20}},
                                  .stroke = {kBlue, 2},
                                  .marker_size = 8});
  const AxesLayout panel = layout_figure(single(axes), fake_measure).panels[0];
  const std::vector<Rect> areas = occupied_areas(axes, panel, fake_measure);
  ASSERT_EQ(areas.size(), 4u);  // three markers, one segment
  for (const Rect& area : areas) {
    EXPECT_TRUE(std::isfinite(area.x) && std::isfinite(area.y) && std::isfinite(area.width) &&
                std::isfinite(area.height));
  }
  // Where the line from (2, 5) to (10, 25) would run, had the missing value not broken it.
  const Vec2 gap = panel.to_page({6, 15});
  const Rect probe{gap.x() - 1, gap.y() - 1, 2, 2};
  for (const Rect& area : areas) EXPECT_FALSE(area.intersects(probe));
  const Vec2 marker = panel.to_page({10, 25});
  EXPECT_EQ(areas[1].width, 8.0);
  EXPECT_NEAR(areas[1].x + 4, marker.x(), 1e-9);
  EXPECT_NEAR(areas[1].y + 4, marker.y(), 1e-9);
}

/// Every x tick label's box, centred under its tick, pt.
std::vector<Rect> x_tick_label_boxes(const AxesLayout& panel) {
  std::vector<Rect> boxes;
  for (std::size_t i = 0; i < panel.x_ticks.values.size(); ++i) {
    const TextSize text = fake_measure(panel.x_ticks.labels[i], Typography{}.tick_label);
    const double x = panel.to_page({panel.x_ticks.values[i], panel.y_min}).x();
    boxes.push_back(
        {x - text.width / 2,
         panel.frame.bottom() + panel.spacing.tick_length + panel.spacing.tick_label_gap,
         text.width, text.height()});
  }
  return boxes;
}

TEST(LayoutFigure, FillsTheCellWithAMetricAgainstAParameter) {
  Axes axes = metric_axes();
  axes.layers.emplace_back(Series{.points = {{1, 12}, {5, 14}, {10, 19}, {20, 28}},
                                  .stroke = {kBlue, 1.5},
                                  .label = "path length"});
  const FigureLayout layout = layout_figure(single(axes), fake_measure);
  expect_inside_page(layout, kPage);
  const AxesLayout& panel = layout.panels[0];
  // No equal aspect: the frame takes what the labels leave of the cell in both directions.
  EXPECT_GT(panel.frame.width, 0.8 * panel.cell.width);
  EXPECT_GT(panel.frame.height, 0.8 * panel.cell.height);
  EXPECT_NEAR(panel.extent.x, panel.cell.x, 1e-9);
  EXPECT_NEAR(panel.extent.bottom(), panel.cell.bottom(), 1e-9);
  EXPECT_EQ(panel.x_min, 1.0);
  EXPECT_EQ(panel.y_max, 30.0);
  EXPECT_GE(panel.x_ticks.values.size(), 3u);
  EXPECT_GE(panel.y_ticks.values.size(), 3u);
  for (double value : panel.x_ticks.values) EXPECT_TRUE(value >= 1.0 && value <= 20.0) << value;
  for (double value : panel.y_ticks.values) EXPECT_TRUE(value >= 0.0 && value <= 30.0) << value;
  EXPECT_EQ(panel.y_ticks.labels.back(), "30");
}

/// Axes with narrow y tick labels and no y axis label (a narrow left margin), no equal aspect.
Axes wide_x_axes(double x_min, double x_max) {
  Axes axes;
  axes.x = {x_min, x_max, ""};
  axes.y = {0, 1, ""};
  axes.equal_aspect = false;
  return axes;
}

TEST(LayoutFigure, ThinsOutXTicksWhoseLabelsWouldRunIntoEachOther) {
  const Axes axes = wide_x_axes(0, 7e15);  // labels of up to 16 digits
  const AxesLayout panel = layout_figure(single(axes), fake_measure).panels[0];
  const std::vector<Rect> boxes = x_tick_label_boxes(panel);
  ASSERT_GE(boxes.size(), 2u);
  for (std::size_t i = 1; i < boxes.size(); ++i) {
    EXPECT_LT(boxes[i - 1].right(), boxes[i].x) << panel.x_ticks.labels[i];
  }
  for (const Rect& box : boxes) EXPECT_TRUE(panel.cell.contains(box)) << box.x;
}

TEST(LayoutFigure, KeepsTheFirstXTickLabelInsideTheCell) {
  const Axes axes = wide_x_axes(1e9, 2e9);  // "1000000000" centred on the frame's left edge
  const AxesLayout panel = layout_figure(single(axes), fake_measure).panels[0];
  ASSERT_EQ(panel.x_ticks.values.front(), 1e9);
  const std::vector<Rect> boxes = x_tick_label_boxes(panel);
  for (const Rect& box : boxes) EXPECT_TRUE(panel.cell.contains(box)) << box.x;
}

TEST(LayoutFigure, LaysOutEmptyAndBrokenRangesWithoutDividingByZero) {
  Axes axes = metric_axes();
  axes.x = {5, 5, "β/α"};      // a single point
  axes.y = {12, 12, "t [s]"};  // every point at one y
  axes.layers.emplace_back(Series{.points = {{5, 12}}, .label = "one run"});
  axes.colorbar = ColorScale{.min = 0, .max = 0};
  const FigureLayout layout = layout_figure(single(axes), fake_measure);
  const AxesLayout& panel = layout.panels[0];
  EXPECT_LT(panel.x_min, 5.0);
  EXPECT_GT(panel.x_max, 5.0);
  EXPECT_LT(panel.y_min, 12.0);
  EXPECT_GT(panel.y_max, 12.0);
  EXPECT_LT(panel.colorbar_min, panel.colorbar_max);
  const Vec2 point = panel.to_page({5, 12});
  EXPECT_NEAR(point.x(), panel.frame.x + panel.frame.width / 2, 1e-6);
  EXPECT_NEAR(point.y(), panel.frame.y + panel.frame.height / 2, 1e-6);
  for (const Ticks* ticks : {&panel.x_ticks, &panel.y_ticks, &panel.colorbar_ticks}) {
    EXPECT_GE(ticks->values.size(), 2u);
    for (double value : ticks->values) EXPECT_TRUE(std::isfinite(value));
  }
  expect_inside_page(layout, kPage);
}

TEST(DrawableRange, KeepsAUsableRangeAndRepairsTheRest) {
  EXPECT_EQ(drawable_range(1, 20), std::make_pair(1.0, 20.0));  // untouched, bit for bit
  EXPECT_EQ(drawable_range(-0.3, 1e-9), std::make_pair(-0.3, 1e-9));
  const auto [low, high] = drawable_range(12, 12);
  EXPECT_NEAR(low, 11.4, 1e-12);
  EXPECT_NEAR(high, 12.6, 1e-12);
  EXPECT_EQ(drawable_range(0, 0), std::make_pair(-0.5, 0.5));
  EXPECT_DOUBLE_EQ(drawable_range(-4, -4).first, -4.2);
  EXPECT_EQ(drawable_range(3, 1), std::make_pair(1.0, 3.0));
  EXPECT_EQ(drawable_range(std::nan(""), 1), std::make_pair(0.0, 1.0));
  EXPECT_EQ(drawable_range(0, std::numeric_limits<double>::infinity()), std::make_pair(0.0, 1.0));
  // A span lost in the values' rounding counts as empty.
  const auto [near_low, near_high] = drawable_range(1e10, 1e10 + 1e-6);
  EXPECT_LT(near_low, 1e10 - 1);
  EXPECT_GT(near_high, 1e10 + 1);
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
