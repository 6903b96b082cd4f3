#include "apfield/render2d.h"

#include <cstdint>

#include <gtest/gtest.h>

namespace apfield {
namespace {

Figure small_figure(const std::string& title) {
  Figure figure{.width = 288, .height = 216, .title = title, .subtitle = "α = 1 · β = 20"};
  Axes axes;
  axes.x = {0, 10, "x [m]"};
  axes.y = {0, 10, "y [m]"};
  axes.layers.emplace_back(Heatmap{.origin = {0.5, 0.5},
                                   .spacing = 1,
                                   .columns = 10,
                                   .rows = 10,
                                   .values = std::vector<double>(100, 0.5),
                                   .scale = {}});
  axes.layers.emplace_back(Quiver{.positions = {{5, 5}}, .directions = {{0, 1}}, .length = 1});
  axes.layers.emplace_back(Path{.points = {{1, 1}, {4, 6}, {9, 9}}, .label = "trajectory"});
  axes.layers.emplace_back(Discs{.centers = {{3, 7}}, .radii = {0.5}, .label = "obstacle"});
  axes.layers.emplace_back(
      Markers{.positions = {{9, 9}}, .shape = MarkerShape::star, .label = "goal"});
  axes.layers.emplace_back(
      Texts{.positions = {{5, 9}}, .texts = {"note"}, .anchors = {TextAnchor::left}});
  axes.colorbar = ColorScale{};
  figure.panels.push_back(axes);
  return figure;
}

std::uint32_t big_endian(const std::string& bytes, std::size_t at) {
  std::uint32_t value = 0;
  for (std::size_t i = 0; i < 4; ++i)
    value = value << 8 | static_cast<unsigned char>(bytes[at + i]);
  return value;
}

TEST(RenderFigure, WritesAPngOfTheRequestedPixelSize) {
  const auto png = render_figure(small_figure("png"), ImageFormat::png, 200.0);
  ASSERT_TRUE(png.ok()) << png.error().message;
  const std::string& bytes = png.value();
  ASSERT_GT(bytes.size(), 33u);
  EXPECT_EQ(bytes.substr(0, 8), "\x89PNG\r\n\x1a\n");
  EXPECT_EQ(bytes.substr(12, 4), "IHDR");
  EXPECT_EQ(big_endian(bytes, 16), 800u);  // 288 pt at 200 dpi
  EXPECT_EQ(big_endian(bytes, 20), 600u);
}

TEST(RenderFigure, WritesSvgAndPdfInPoints) {
  const auto svg = render_figure(small_figure("svg"), ImageFormat::svg);
  ASSERT_TRUE(svg.ok()) << svg.error().message;
  EXPECT_EQ(svg.value().rfind("<?xml", 0), 0u);
  EXPECT_NE(svg.value().find("width=\"288pt\""), std::string::npos);
  const auto pdf = render_figure(small_figure("pdf"), ImageFormat::pdf);
  ASSERT_TRUE(pdf.ok()) << pdf.error().message;
  EXPECT_EQ(pdf.value().rfind("%PDF-", 0), 0u);
  EXPECT_NE(pdf.value().find("/FontFile2"), std::string::npos);  // embedded TrueType
  EXPECT_EQ(pdf.value().find("/Type3"), std::string::npos);
  EXPECT_NE(pdf.value().find("/CreationDate (20000101000000Z)"), std::string::npos);  // fixed
}

TEST(RenderFigure, GivesTheSameBytesEveryTimeWhateverWasDrawnBefore) {
  for (ImageFormat format : {ImageFormat::png, ImageFormat::svg, ImageFormat::pdf}) {
    const std::string first = render_figure(small_figure("same"), format).value();
    ASSERT_TRUE(render_figure(small_figure("something else"), format).ok());
    const std::string second = render_figure(small_figure("same"), format).value();
    EXPECT_EQ(first, second) << to_string(format);
  }
}

TEST(RenderFigure, RefusesAnImageBeyondTheSizeLimit) {
  Figure huge = small_figure("huge");
  huge.width = 72.0 * kMaxImageSide;
  const auto png = render_figure(huge, ImageFormat::png, 100.0);
  ASSERT_FALSE(png.ok());
  EXPECT_NE(png.error().message.find("limit"), std::string::npos);
}

TEST(FigureFont, IsDejaVuSansFromItsFile) {
  const auto font = figure_font();
  ASSERT_TRUE(font.ok()) << font.error().message;
  EXPECT_EQ(font.value().family, "DejaVu Sans");
  EXPECT_FALSE(font.value().version.empty());
}

TEST(RenderDocument, PutsOneFigureOnEachPage) {
  const auto pdf = render_document({{small_figure("one"), "First caption."},
                                    {small_figure("two"),
                                     "Second caption, long enough to wrap "
                                     "onto a second line under the figure."}},
                                   "Two figures");
  ASSERT_TRUE(pdf.ok()) << pdf.error().message;
  EXPECT_NE(pdf.value().find("/Count 2"), std::string::npos);
}

TEST(ImageFormatNames, RoundTrip) {
  for (ImageFormat format : {ImageFormat::png, ImageFormat::svg, ImageFormat::pdf}) {
    EXPECT_EQ(image_format_from_string(to_string(format)), format);
  }
  EXPECT_EQ(image_format_from_string("jpeg"), std::nullopt);
}

}  // namespace
}  // namespace apfield
