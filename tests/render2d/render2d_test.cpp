#include "apfield/render2d/render2d.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "png_pixels.h"
#include "support/temporary_directory.h"
#include <gtest/gtest.h>

#include "apfield/figure/figure_layout.h"

namespace apfield {
namespace {

using testing::decode_png;
using testing::Pixels;
using testing::Rgb;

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

TEST(RenderFigure, WritesItsDpiIntoThePngAsPixelsPerMetre) {
  for (const double dpi : {72.0, 100.0, 300.0, 600.0}) {
    const auto png = render_figure(small_figure("dpi"), ImageFormat::png, dpi);
    ASSERT_TRUE(png.ok()) << png.error().message;
    const std::optional<testing::PixelDensity> density = testing::pixel_density(png.value());
    ASSERT_TRUE(density.has_value()) << dpi << " dpi: no pHYs chunk";
    EXPECT_TRUE(density->per_metre);
    EXPECT_EQ(static_cast<long>(density->x), std::lround(dpi / 0.0254)) << dpi << " dpi";
    EXPECT_EQ(density->y, density->x);
    // Printed at its pHYs, the figure is as wide as its page: 288 pt, 4 in.
    const double printed_inches =
        decode_png(png.value()).width / (static_cast<double>(density->x) * 0.0254);
    EXPECT_NEAR(printed_inches, 4.0, 0.005) << dpi << " dpi";
  }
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

#if defined(APFIELD_PDFINFO) && defined(APFIELD_PDFTOTEXT)
/// What `command` prints on standard output.
std::string output_of(const std::string& command) {
  std::string output;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return output;
  std::array<char, 4096> buffer{};
  while (const std::size_t read = std::fread(buffer.data(), 1, buffer.size(), pipe))
    output.append(buffer.data(), read);
  pclose(pipe);
  return output;
}

/// The size of every page pdfinfo lists ("595.276 x 841.89 pts (A4)"), from its "Page N size:"
/// lines.
std::vector<std::string> page_sizes(const std::filesystem::path& pdf) {
  std::istringstream info(
      output_of(std::string(APFIELD_PDFINFO) + " -f 1 -l 999 '" + pdf.string() + "'"));
  std::vector<std::string> sizes;
  for (std::string line; std::getline(info, line);) {
    const std::size_t label = line.find(" size:");
    if (!line.starts_with("Page ") || label == std::string::npos) continue;
    const std::size_t value = line.find_first_not_of(' ', label + 6);
    sizes.push_back(line.substr(value));
  }
  return sizes;
}
#endif

using RenderDocumentFiles = testing::TemporaryDirectoryTest;

TEST_F(RenderDocumentFiles, GivesEveryPageThePaperSizeAndCaptionsAsText) {
#if defined(APFIELD_PDFINFO) && defined(APFIELD_PDFTOTEXT)
  Figure wide = small_figure("wide");
  wide.width = 1080;
  wide.height = 446;
  Figure tall = small_figure("tall");
  tall.width = 252;
  tall.height = 700;
  const std::vector<DocumentPage> pages{
      {small_figure("square"), "Figure 1: a small square figure, scaled to the text width."},
      {wide, "Figure 2: a wide figure of three panels."},
      {tall, "Figure 3: a figure taller than the page's text area once scaled to its width."}};
  for (const auto& [paper, expected] : {std::pair{PaperSize::a4, "595.276 x 841.89 pts (A4)"},
                                        std::pair{PaperSize::letter, "612 x 792 pts (letter)"}}) {
    const auto pdf = render_document(pages, "Three figures", paper);
    ASSERT_TRUE(pdf.ok()) << pdf.error().message;
    const std::filesystem::path path = dir_ / "document.pdf";
    std::ofstream(path, std::ios::binary) << pdf.value();
    const std::vector<std::string> sizes = page_sizes(path);
    ASSERT_EQ(sizes.size(), pages.size());
    for (const std::string& size : sizes) EXPECT_EQ(size, expected);
    const std::string text =
        output_of(std::string(APFIELD_PDFTOTEXT) + " '" + path.string() + "' -");
    EXPECT_NE(text.find("Figure 1: a small square figure"), std::string::npos) << text;
    EXPECT_NE(text.find("Figure 2: a wide figure of three panels."), std::string::npos) << text;
    EXPECT_NE(text.find("Figure 3: a figure taller"), std::string::npos) << text;
  }
#else
  GTEST_SKIP() << "pdfinfo or pdftotext not found (scripts/setup installs poppler-utils)";
#endif
}

TEST(PaperNames, RoundTrip) {
  for (const Paper& paper : kPapers) EXPECT_EQ(paper_named(paper.key), paper.size);
  EXPECT_EQ(paper_named("a5"), std::nullopt);
}

// --- category maps and series --------------------------------------------------------------

/// `color` as 8-bit RGB, composited over white.
Rgb on_white(const Color& color) {
  auto channel = [&color](double c) {
    return static_cast<int>(std::lround(255 * (color.alpha * c + 1 - color.alpha)));
  };
  return {channel(color.red), channel(color.green), channel(color.blue)};
}

void expect_color(const Rgb& actual, const Rgb& expected, const std::string& where) {
  for (std::size_t c = 0; c < 3; ++c) {
    EXPECT_NEAR(actual[c], expected[c], 1) << where << ", channel " << c;
  }
}

const Color kCategoryColors[] = {{1, 0, 0}, {0, 0.6, 0}, {0, 0, 1}, {0.4, 0.2, 0.8, 0.5}};

/// A 4 x 3 map filling axes [0, 4] x [0, 3]: cell (i, j) has category (i + j) % 4, except cell
/// (3, 2) (none) and cell (0, 2) (an index without a category).
CategoryMap four_by_three() {
  CategoryMap map{.origin = {0.5, 0.5}, .spacing = 1, .columns = 4, .rows = 3};
  for (int j = 0; j < 3; ++j) {
    for (int i = 0; i < 4; ++i) map.cells.push_back(static_cast<std::uint8_t>((i + j) % 4));
  }
  map.cells[11] = kNoCategory;
  map.cells[8] = 7;
  for (const Color& color : kCategoryColors) map.categories.push_back({color, "category"});
  return map;
}

/// A 140 x 110 pt figure with one undecorated axes over [0, 4] x [0, 3] and nothing else, so that
/// its layout needs no font: the frame is the page less 10 pt a side.
Figure bare_figure(Layer layer) {
  Figure figure{.width = 140, .height = 110, .legend = LegendPlacement::none};
  Axes axes{.x = {0, 4, ""}, .y = {0, 3, ""}, .equal_aspect = false, .decorations = false};
  axes.layers.push_back(std::move(layer));
  figure.panels.push_back(std::move(axes));
  return figure;
}

/// The renderer's layout of a bare figure (any text measurer will do: it measures no text).
AxesLayout bare_layout(const Figure& figure) {
  const AxesLayout panel =
      layout_figure(figure, [](const std::string&, double) { return TextSize{}; }).panels[0];
  EXPECT_EQ(panel.frame.x, 10.0);
  EXPECT_EQ(panel.frame.width, 120.0);
  return panel;
}

/// The colour four_by_three() gives cell (i, j) on the white frame.
Rgb four_by_three_color(int i, int j) {
  if ((i == 3 && j == 2) || (i == 0 && j == 2)) return {255, 255, 255};
  return on_white(kCategoryColors[static_cast<std::size_t>((i + j) % 4)]);
}

std::string cell_name(int i, int j) {
  return "cell (" + std::to_string(i) + ", " + std::to_string(j) + ")";
}

TEST(RenderCategoryMap, ColoursEachCellByItsCategoryInAPng) {
  const Figure figure = bare_figure(four_by_three());
  const AxesLayout layout = bare_layout(figure);
  const auto png = render_figure(figure, ImageFormat::png, 72.0);
  ASSERT_TRUE(png.ok()) << png.error().message;
  const Pixels pixels = decode_png(png.value());
  ASSERT_EQ(pixels.width, 140);
  for (int j = 0; j < 3; ++j) {
    for (int i = 0; i < 4; ++i) {
      expect_color(pixels.at(layout.to_page({i + 0.5, j + 0.5})), four_by_three_color(i, j),
                   cell_name(i, j));
    }
  }
}

TEST(RenderCategoryMap, DrawsCellsCrispWithoutSeams) {
  const Figure figure = bare_figure(four_by_three());
  const AxesLayout layout = bare_layout(figure);
  const Pixels pixels = decode_png(render_figure(figure, ImageFormat::png, 72.0).value());
  // Cells are 30 px; the pixels either side of each boundary have their own cell's colour, with
  // neither a blend (smoothing) nor a lighter line (a seam) between them.
  for (int j = 0; j < 2; ++j) {
    for (int i = 0; i < 3; ++i) {
      const Vec2 corner = layout.to_page({i + 1.0, j + 1.0});
      const Vec2 left = corner + Vec2(-0.5, 12), right = corner + Vec2(0.5, 12);
      const Vec2 below = corner + Vec2(-12, 0.5), above = corner + Vec2(-12, -0.5);
      expect_color(pixels.at(left), four_by_three_color(i, j),
                   cell_name(i, j) + " at its right edge");
      expect_color(pixels.at(below), four_by_three_color(i, j),
                   cell_name(i, j) + " at its top edge");
      expect_color(pixels.at(right), four_by_three_color(i + 1, j),
                   cell_name(i + 1, j) + " at its left");
      expect_color(pixels.at(above), four_by_three_color(i, j + 1),
                   cell_name(i, j + 1) + " at its bottom");
    }
  }
}

/// How many times `part` occurs in `text`.
std::size_t occurrences(const std::string& text, const std::string& part) {
  std::size_t count = 0;
  for (std::size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + 1))
    ++count;
  return count;
}

/// A 400 x 400 basin map of four sectors about its centre.
CategoryMap large_basin_map() {
  CategoryMap map{.origin = {0.005, 0.005}, .spacing = 0.01, .columns = 400, .rows = 400};
  for (int j = 0; j < 400; ++j) {
    for (int i = 0; i < 400; ++i) {
      const double angle = std::atan2(j - 199.5, i - 199.5 + 0.3 * (j - 199.5));
      map.cells.push_back(static_cast<std::uint8_t>(std::lround(angle / 1.6 + 2) % 4));
    }
  }
  for (const Color& color : kCategoryColors) map.categories.push_back({color, ""});
  return map;
}

TEST(RenderCategoryMap, IsOneSmallImageInSvgAndPdf) {
  Figure figure = bare_figure(large_basin_map());
  figure.panels[0].x = {0, 4, ""};
  for (ImageFormat format : {ImageFormat::svg, ImageFormat::pdf}) {
    const auto bytes = render_figure(figure, format);
    ASSERT_TRUE(bytes.ok()) << bytes.error().message;
    EXPECT_LT(bytes.value().size(), 50'000u) << to_string(format);  // 160 000 cells: about 6 kB
  }
  const std::string svg = render_figure(figure, ImageFormat::svg).value();
  EXPECT_EQ(svg.find("<image "), svg.rfind("<image "));
  // The page, the frame's background, the frame's clip and the cells' one rectangle: no shape
  // for each cell.
  EXPECT_LE(occurrences(svg, "<rect") + occurrences(svg, "<path"), 4u);
}

TEST(RenderCategoryMap, AsksSvgViewersForCrispCellsAndLeavesHeatMapsSmooth) {
  Figure figure = small_figure("heat map and categories");  // a 10 x 10 heat map
  figure.panels[0].layers.emplace_back(four_by_three());
  const std::string svg = render_figure(figure, ImageFormat::svg).value();
  ASSERT_EQ(occurrences(svg, "<image "), 2u);
  ASSERT_EQ(occurrences(svg, "image-rendering=\"optimizeSpeed\""), 1u);
  const std::size_t crisp = svg.find("image-rendering");
  const std::size_t tag = svg.rfind("<image ", crisp);
  EXPECT_EQ(svg.find("width=\"4\" height=\"3\"", tag), svg.find("width=", tag));
  EXPECT_EQ(render_figure(small_figure("heat map"), ImageFormat::svg).value().find("rendering"),
            std::string::npos);
  // PDF viewers are told not to interpolate the cells, and still to interpolate the heat map.
  const std::string pdf = render_figure(figure, ImageFormat::pdf).value();
  EXPECT_GE(occurrences(pdf, "/Interpolate false"), 1u);  // the cells (and their mask)
  EXPECT_EQ(occurrences(pdf, "/Interpolate true"), 1u);   // the heat map
}

TEST(RenderBand, IsAsWideAsItsWidthInDataUnitsWithRoundEnds) {
  const Figure figure =
      bare_figure(Band{.points = {{1, 1.5}, {3, 1.5}}, .width = 1.0, .color = {0, 0, 1}});
  const AxesLayout layout = bare_layout(figure);
  const Pixels pixels = decode_png(render_figure(figure, ImageFormat::png, 72.0).value());
  const Rgb blue{0, 0, 255};
  const Rgb white{255, 255, 255};
  EXPECT_EQ(pixels.at(layout.to_page({2, 1.5 + 0.45})), blue);
  EXPECT_EQ(pixels.at(layout.to_page({2, 1.5 - 0.45})), blue);
  EXPECT_EQ(pixels.at(layout.to_page({2, 1.5 + 0.55})), white);
  EXPECT_EQ(pixels.at(layout.to_page({2, 1.5 - 0.55})), white);
  // Round caps: half a width beyond each end on the line, not at the corners of a square cap.
  EXPECT_EQ(pixels.at(layout.to_page({0.55, 1.5})), blue);
  EXPECT_EQ(pixels.at(layout.to_page({0.6, 1.9})), white);
}

const Color kLine{0, 0, 1};
const Color kMarker{1, 0, 0};

/// A bare figure of one dark heat map (the low end of viridis) over axes [0, 4] x [0, 3], with
/// `layer` over it.
Figure dark_heatmap_figure(std::optional<Layer> layer, std::optional<ColorScale> colorbar) {
  Figure figure = bare_figure(Heatmap{.origin = {0.5, 0.5},
                                      .spacing = 1,
                                      .columns = 4,
                                      .rows = 3,
                                      .values = std::vector<double>(12, 0.0),
                                      .scale = {}});
  if (layer) figure.panels[0].layers.push_back(std::move(*layer));
  figure.panels[0].colorbar = std::move(colorbar);
  return figure;
}

TEST(RenderPath, DrawsItsCasingUnderTheLineSoThatItReadsOnADarkHeatMap) {
  const Path path{.points = {{0.2, 1.5}, {3.8, 1.5}}, .stroke = {{0.04, 0.24, 0.55}, 2.0}};
  Path cased = path;
  cased.casing = Stroke{{1, 1, 1}, 8.0};
  for (const bool with_casing : {false, true}) {
    const Figure figure = dark_heatmap_figure(with_casing ? cased : path, std::nullopt);
    const AxesLayout layout = bare_layout(figure);
    const Pixels pixels = decode_png(render_figure(figure, ImageFormat::png, 72.0).value());
    const Vec2 centre = layout.to_page({2.0, 1.5});
    expect_color(pixels.at(centre), {10, 61, 140}, "on the line");
    // 3 pt from the line's centre: outside its 2 pt stroke, inside the 8 pt casing.
    const Rgb beside = pixels.at(centre + Vec2(0.5, 3.5));
    if (with_casing) {
      expect_color(beside, {255, 255, 255}, "beside the line, on the casing");
    } else {
      expect_color(beside, on_white(color_at(ColorMap::viridis, 0.0)), "beside the line");
    }
  }
}

/// The pixels of row `y` in the yellow of viridis' top end.
int yellow_pixels(const Pixels& pixels, double y) {
  int count = 0;
  for (int x = 0; x < pixels.width; ++x) {
    const Rgb p = pixels.at({x + 0.5, y});
    count += p[0] > 200 && p[1] > 180 && p[2] < 120;
  }
  return count;
}

TEST(RenderColorbar, EndsAScaleClippedAboveInATriangleOfItsTopColour) {
  ColorScale scale{.map = ColorMap::viridis, .min = 0.0, .max = 1.0};
  const double frame_top = layout_figure(dark_heatmap_figure(std::nullopt, scale),
                                         [](const std::string&, double) { return TextSize{}; })
                               .panels[0]
                               .frame.y;
  const auto row_width = [&](bool clipped, double below_top) {
    scale.clipped_high = clipped;
    const Figure figure = dark_heatmap_figure(std::nullopt, scale);
    return yellow_pixels(decode_png(render_figure(figure, ImageFormat::png, 72.0).value()),
                         frame_top + below_top);
  };
  // 3 pt below the frame's top the full bar is 12 pt wide; the triangle, whose tip is there,
  // about 4 pt; below the triangle's base the bar is whole again.
  EXPECT_GE(row_width(false, 3.5), 10);
  EXPECT_LE(row_width(true, 3.5), 6);
  EXPECT_GE(row_width(true, 3.5), 1);
  EXPECT_GE(row_width(true, Spacing{}.colorbar_triangle + 2.5), 10);
}

/// The darkest pixel of the 3 x 3 around `p`, by its sum of channels: where a thin line passes.
int darkest_near(const Pixels& pixels, const Vec2& p) {
  int darkest = 3 * 255;
  for (int dx = -1; dx <= 1; ++dx) {
    for (int dy = -1; dy <= 1; ++dy) {
      const Rgb c = pixels.at(p + Vec2(dx, dy));
      darkest = std::min(darkest, c[0] + c[1] + c[2]);
    }
  }
  return darkest;
}

TEST(RenderInset, OutlinesTheRegionJoinsItToTheBoxAndClipsTheMagnifiedView) {
  Figure figure{.width = 300, .height = 300, .legend = LegendPlacement::none};
  Axes axes{.x = {0, 10, ""}, .y = {0, 10, ""}, .equal_aspect = false, .decorations = false};
  axes.layers.emplace_back(Path{.points = {{0, 5}, {10, 5}}, .stroke = {kLine, 6}});
  // Just outside the region: its inset glyph would overhang the box's right edge.
  axes.layers.emplace_back(Markers{.positions = {{6.1, 5}}, .size = 10, .fill = kMarker});
  axes.inset = Inset{4, 6, 4, 6, Corner::upper_right};
  figure.panels.push_back(std::move(axes));
  const AxesLayout layout =
      layout_figure(figure, [](const std::string&, double) { return TextSize{}; }).panels[0];
  ASSERT_TRUE(layout.inset.has_value());
  const InsetLayout& inset = *layout.inset;
  const Pixels pixels = decode_png(render_figure(figure, ImageFormat::png, 72.0).value());
  const AxesLayout view = inset_view(layout);
  // The line through the region, magnified in the box, and still as wide (6 pt, not 6 x 5.6).
  const Vec2 middle = view.to_page({5, 5});
  expect_color(pixels.at(middle), on_white(kLine), "the inset's line");
  expect_color(pixels.at(middle + Vec2(0, 5)), {255, 255, 255}, "beside the inset's line");
  // Clipped: the magnified line stops at the box, where the main plot is white.
  expect_color(pixels.at({inset.box.right() + 3, middle.y()}), {255, 255, 255}, "right of the box");
  expect_color(pixels.at({inset.box.right() + 2, middle.y() - 3}), {255, 255, 255},
               "where the glyph would overhang the box");
  expect_color(pixels.at({inset.box.x - 3, middle.y()}), {255, 255, 255}, "left of the box");
  // The region's outline and the two connectors, grey on white.
  EXPECT_LT(darkest_near(pixels, {inset.outline.x, inset.outline.y + 5}), 600) << "outline";
  ASSERT_EQ(inset.connectors.size(), 2u);
  for (const auto& [from, to] : inset.connectors) {
    EXPECT_LT(darkest_near(pixels, (from + to) / 2), 700) << "connector";
  }
  expect_color(pixels.at({inset.outline.x + 5, inset.outline.y + 5}), {255, 255, 255},
               "inside the outline, off the line");
}

TEST(RenderSeries, DrawsMarkersOnTheLineAndBreaksItAtMissingValues) {
  Series series{.points = {{1, 1}, {2, std::nan("")}, {3, 2}, {4, 2}},
                .stroke = {kLine, 2},
                .marker_size = 10};
  series.marker_fill = kMarker;
  const Figure figure = bare_figure(series);
  const AxesLayout layout = bare_layout(figure);
  const Pixels pixels = decode_png(render_figure(figure, ImageFormat::png, 72.0).value());
  expect_color(pixels.at(layout.to_page({1, 1})), on_white(kMarker), "marker at (1, 1)");
  expect_color(pixels.at(layout.to_page({3, 2})), on_white(kMarker), "marker at (3, 2)");
  expect_color(pixels.at(layout.to_page({3.5, 2})), on_white(kLine), "line from (3, 2) to (4, 2)");
  // No line from (1, 1) to (3, 2) across the missing value, and no marker for it.
  expect_color(pixels.at(layout.to_page({2, 1.5})), {255, 255, 255}, "the gap");
  // A marker on the frame's edge is drawn whole.
  expect_color(pixels.at(layout.to_page({4, 2}) + Vec2(2.5, 0)), on_white(kMarker),
               "marker at (4, 2), outside the frame");
}

TEST(RenderSeries, FillsMarkersWithTheLineColourByDefault) {
  const Color green{0, 0.6, 0};
  const Figure figure = bare_figure(Series{.points = {{2, 1.5}}, .stroke = {green, 1}});
  const AxesLayout layout = bare_layout(figure);
  const Pixels pixels = decode_png(render_figure(figure, ImageFormat::png, 72.0).value());
  expect_color(pixels.at(layout.to_page({2, 1.5})), on_white(green), "a single point's marker");
  expect_color(pixels.at(layout.to_page({2, 1.5}) + Vec2(5, 0)), {255, 255, 255},
               "beyond the 6 pt marker");
}

/// Both new layers with their legend on metric axes, with labels.
Figure series_and_categories() {
  Figure figure{.width = 360, .height = 260, .title = "β/α against path length"};
  Axes axes{.x = {1, 20, "β/α"}, .y = {0, 30, "path length [m]"}, .equal_aspect = false};
  CategoryMap map = four_by_three();
  map.origin = {2, 2};
  map.spacing = 2;
  map.categories[0].label = "reaches the goal";
  map.categories[1].label = "stalls";
  axes.layers.emplace_back(std::move(map));
  axes.layers.emplace_back(Series{.points = {{1, 12}, {5, std::nan("")}, {10, 16}, {20, 27}},
                                  .stroke = {kLine, 1.5},
                                  .marker = MarkerShape::square,
                                  .label = "integrator"});
  figure.panels.push_back(std::move(axes));
  return figure;
}

TEST(RenderSeries, GivesTheSameBytesEveryTimeInEveryFormat) {
  for (ImageFormat format : {ImageFormat::png, ImageFormat::svg, ImageFormat::pdf}) {
    const std::string first = render_figure(series_and_categories(), format).value();
    ASSERT_TRUE(render_figure(small_figure("something else"), format).ok());
    const std::string second = render_figure(series_and_categories(), format).value();
    EXPECT_EQ(first, second) << to_string(format);
  }
}

using RenderFiles = testing::TemporaryDirectoryTest;

TEST_F(RenderFiles, SeriesAndCategoryMapSvgParsesAsXml) {
#ifdef APFIELD_XMLLINT
  const auto svg = render_figure(series_and_categories(), ImageFormat::svg);
  ASSERT_TRUE(svg.ok()) << svg.error().message;
  const std::filesystem::path path = dir_ / "figure.svg";
  std::ofstream(path, std::ios::binary) << svg.value();
  const std::string command = std::string(APFIELD_XMLLINT) + " --noout '" + path.string() + "'";
  EXPECT_EQ(std::system(command.c_str()), 0) << command;
#else
  GTEST_SKIP() << "xmllint not found (scripts/setup installs it)";
#endif
}

TEST(ImageFormatNames, RoundTrip) {
  for (ImageFormat format : {ImageFormat::png, ImageFormat::svg, ImageFormat::pdf}) {
    EXPECT_EQ(image_format_from_string(to_string(format)), format);
  }
  EXPECT_EQ(image_format_from_string("jpeg"), std::nullopt);
}

}  // namespace
}  // namespace apfield
