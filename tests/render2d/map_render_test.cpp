#include <cmath>
#include <set>
#include <string>

#include "png_pixels.h"
#include "support/map_fixture.h"
#include <gtest/gtest.h>

#include "apfield/core/simulation.h"
#include "apfield/figure/figure_builder.h"
#include "apfield/figure/figure_layout.h"
#include "apfield/render2d/render2d.h"

namespace apfield {
namespace {

using testing::decode_png;
using testing::Pixels;
using testing::Rgb;

Rgb opaque(const Color& color) {
  auto channel = [](double c) { return static_cast<int>(std::lround(255 * c)); };
  return {channel(color.red), channel(color.green), channel(color.blue)};
}

const Rgb kWhite{255, 255, 255};

/// The hand-made map alone, drawn without axes, title or legend on a 300 pt square page: its
/// frame, 10 pt in from each side, gives each 1 m cell 28 pt, whole pixels at 72 dpi.
Figure map_only() {
  static const Scenario scenario = testing::hand_made_map_scenario();
  static const SimulationResult result = simulate(scenario.simulation);
  FigureSpec spec;
  spec.show = {FigureElement::obstacles};
  spec.axes = false;
  spec.parameters = false;
  spec.legend = LegendPlacement::none;
  Figure figure = build_figure(spec, {{"", &scenario, &result}});
  figure.title.clear();
  figure.width = figure.height = 300;
  return figure;
}

AxesLayout layout_of(const Figure& figure) {
  const AxesLayout panel =
      layout_figure(figure, [](const std::string&, double) { return TextSize{}; }).panels[0];
  EXPECT_EQ(panel.frame.x, 10.0);
  EXPECT_EQ(panel.frame.width, 280.0);
  return panel;
}

/// The colour the hand-made map gives cell (column, row).
Rgb cell_color(int column, int row) {
  if (column == 9) return opaque(palette::kMapUnknown);
  if (column >= 4 && column <= 5 && row >= 4 && row <= 5) return opaque(palette::kMapOccupied);
  return kWhite;
}

TEST(RenderMap, DrawsEveryCellInExactlyItsColourWithCrispEdges) {
  const Figure figure = map_only();
  const AxesLayout layout = layout_of(figure);
  const auto png = render_figure(figure, ImageFormat::png, 72.0);
  ASSERT_TRUE(png.ok()) << png.error().message;
  const Pixels pixels = decode_png(png.value());
  ASSERT_EQ(pixels.width, 300);
  for (int row = 0; row < 10; ++row) {
    for (int column = 0; column < 10; ++column) {
      const Vec2 centre = layout.to_page({column + 0.5, row + 0.5});
      for (const Vec2& offset : {Vec2(0, 0), Vec2(-11, -11), Vec2(11, 11), Vec2(-11, 11)}) {
        EXPECT_EQ(pixels.at(centre + offset), cell_color(column, row))
            << "cell (" << column << ", " << row << ")";
      }
    }
  }
  // Cell edges fall on whole pixels here: a crisp map has no other colour anywhere in the frame,
  // where smoothing would blend the cells' colours along every edge.
  std::set<Rgb> colors;
  for (int y = 10; y < 290; ++y) {
    for (int x = 10; x < 290; ++x) colors.insert(pixels.at(Vec2(x + 0.5, y + 0.5)));
  }
  EXPECT_EQ(colors,
            (std::set<Rgb>{kWhite, opaque(palette::kMapOccupied), opaque(palette::kMapUnknown)}));
}

TEST(RenderMap, KeepsTheGreyLevelsApartInPrint) {
  // Free, unknown and occupied cells differ by at least a fifth of the grey scale.
  const int unknown = opaque(palette::kMapUnknown)[0];
  const int occupied = opaque(palette::kMapOccupied)[0];
  EXPECT_GE(255 - unknown, 51);
  EXPECT_GE(unknown - occupied, 51);
}

TEST(RenderMap, EmbedsOneImageSvgViewersAreToldToDrawPixelated) {
  const auto svg = render_figure(map_only(), ImageFormat::svg);
  ASSERT_TRUE(svg.ok()) << svg.error().message;
  const std::string& text = svg.value();
  const std::size_t image = text.find("<image ");
  ASSERT_NE(image, std::string::npos);
  EXPECT_EQ(image, text.rfind("<image "));
  const std::size_t end = text.find("/>", image);
  const std::string tag = text.substr(image, end - image);
  EXPECT_NE(tag.find("width=\"10\" height=\"10\""), std::string::npos) << tag.substr(0, 200);
  EXPECT_NE(tag.find("image-rendering:pixelated"), std::string::npos) << tag.substr(0, 200);
  EXPECT_NE(tag.find("data:image/png;base64,"), std::string::npos);
}

TEST(RenderMap, EmbedsAnImagePdfViewersAreToldNotToInterpolate) {
  const auto pdf = render_figure(map_only(), ImageFormat::pdf);
  ASSERT_TRUE(pdf.ok()) << pdf.error().message;
  const std::string& text = pdf.value();
  const std::size_t image = text.find("/Subtype /Image");
  ASSERT_NE(image, std::string::npos);
  const std::size_t dictionary_end = text.find(">>", image);
  const std::string dictionary = text.substr(image, dictionary_end - image);
  EXPECT_NE(dictionary.find("/Width 10"), std::string::npos) << dictionary;
  EXPECT_NE(dictionary.find("/Interpolate false"), std::string::npos) << dictionary;
  EXPECT_EQ(text.find("/Interpolate true"), std::string::npos);
}

}  // namespace
}  // namespace apfield
