#include "svg_canvas.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "font.h"
#include "png_pixels.h"
#include "support/temporary_directory.h"
#include <gtest/gtest.h>
#include <libxml/parser.h>
#include <libxml/tree.h>

#include "apfield/compare/image_compare.h"
#include "apfield/figure/figure_layout.h"
#include "apfield/render2d/render2d.h"

namespace apfield {
namespace {

const Color kBlueLine{0.0, 0.447, 0.698};

/// Every layer kind that carries text or an image, with a legend and a colour bar.
Figure layered_figure(const std::string& title) {
  Figure figure{.width = 360, .height = 270, .title = title, .subtitle = "α = 1 · β = 20"};
  Axes axes{.x = {0, 10, "x [m]"}, .y = {0, 10, "y [m]"}};
  std::vector<double> values(100);
  for (std::size_t k = 0; k < values.size(); ++k) values[k] = static_cast<double>(k % 10) / 9.0;
  axes.layers.emplace_back(
      Heatmap{.origin = {0.5, 0.5}, .spacing = 1, .columns = 10, .rows = 10, .values = values});
  axes.layers.emplace_back(Quiver{.positions = {{5, 5}, {6, 5}, {7, 5}},
                                  .directions = {{0, 1}, {1, 0}, {0.6, 0.8}},
                                  .length = 0.8,
                                  .color = {0.1, 0.1, 0.1}});
  axes.layers.emplace_back(Path{.points = {{1, 1}, {4, 6}, {9, 9}},
                                .stroke = {kBlueLine, 1.6, {4.0, 2.0}},
                                .label = "trajectory"});
  axes.layers.emplace_back(Discs{.centers = {{3, 7}}, .radii = {0.8}, .label = "obstacle"});
  axes.layers.emplace_back(
      Markers{.positions = {{9, 9}}, .shape = MarkerShape::star, .label = "goal"});
  axes.layers.emplace_back(Texts{
      .positions = {{5, 9}}, .texts = {"a <note> & \"more\""}, .anchors = {TextAnchor::left}});
  axes.colorbar = ColorScale{.label = "U [J]"};
  figure.panels.push_back(std::move(axes));
  return figure;
}

/// A metric plot: a series with markers over a category map, two panels with letters.
Figure metric_figure() {
  Figure figure{
      .width = 468, .height = 234, .title = "β/α against path length", .panel_letters = true};
  for (int panel = 0; panel < 2; ++panel) {
    Axes axes{.x = {1, 20, "β/α"},
              .y = {0, 30, "path length [m]"},
              .equal_aspect = false,
              .title = panel == 0 ? "integrator" : "unicycle"};
    CategoryMap map{.origin = {3, 3}, .spacing = 2, .columns = 4, .rows = 3};
    map.cells = {0, 1, 0, 1, 1, 0, 1, 0, 0, 0, 1, kNoCategory};
    map.categories = {{{0.0, 0.62, 0.45}, "reaches the goal"}, {{0.8, 0.47, 0.65}, "stalls"}};
    axes.layers.emplace_back(std::move(map));
    axes.layers.emplace_back(Series{.points = {{1, 12}, {5, std::nan("")}, {10, 16}, {20, 27}},
                                    .stroke = {kBlueLine, 1.5},
                                    .marker = MarkerShape::square,
                                    .label = "path length"});
    figure.panels.push_back(std::move(axes));
  }
  return figure;
}

/// Text only: a title, a subtitle, a frame with ticks and axis labels, nothing inside.
Figure text_figure() {
  Figure figure{
      .width = 324, .height = 252, .title = "Where the text goes", .subtitle = "k = 2, β = 20α"};
  figure.panels.push_back(Axes{.x = {-2, 8, "x position [m]"}, .y = {0, 5, "y position [m]"}});
  return figure;
}

// --- the SVG document, read with libxml2 ------------------------------------------------

using DocumentPtr = std::unique_ptr<xmlDoc, decltype(&xmlFreeDoc)>;

DocumentPtr parse(const std::string& svg) {
  return {xmlReadMemory(svg.data(), static_cast<int>(svg.size()), "figure.svg", nullptr,
                        XML_PARSE_NONET),
          xmlFreeDoc};
}

std::string name_of(const xmlNode* node) { return reinterpret_cast<const char*>(node->name); }

std::string attribute(const xmlNode* node, const char* name) {
  xmlChar* value = xmlGetProp(node, reinterpret_cast<const xmlChar*>(name));
  if (value == nullptr) return {};
  std::string text(reinterpret_cast<const char*>(value));
  xmlFree(value);
  return text;
}

std::string content(const xmlNode* node) {
  xmlChar* value = xmlNodeGetContent(node);
  std::string text(reinterpret_cast<const char*>(value));
  xmlFree(value);
  return text;
}

/// Every element below `node`, in document order.
void collect(const xmlNode* node, std::vector<const xmlNode*>& elements) {
  for (const xmlNode* child = node->children; child != nullptr; child = child->next) {
    if (child->type != XML_ELEMENT_NODE) continue;
    elements.push_back(child);
    collect(child, elements);
  }
}

struct SvgText {
  std::string text;
  double x = 0, y = 0, size = 0;
  std::string anchor, family, transform;
};

struct ParsedSvg {
  bool parsed = false;
  std::map<std::string, int> element_counts;
  std::vector<SvgText> texts;

  /// The first text element showing `text` (anchored by `anchor`, when given).
  const SvgText* find(const std::string& text, const std::string& anchor = "") const {
    auto it = std::find_if(texts.begin(), texts.end(), [&](const SvgText& t) {
      return t.text == text && (anchor.empty() || t.anchor == anchor);
    });
    return it == texts.end() ? nullptr : &*it;
  }
};

ParsedSvg read_svg(const std::string& svg) {
  ParsedSvg out;
  const DocumentPtr document = parse(svg);
  if (document == nullptr) return out;
  const xmlNode* root = xmlDocGetRootElement(document.get());
  if (root == nullptr || name_of(root) != "svg") return out;
  out.parsed = true;
  std::vector<const xmlNode*> elements;
  collect(root, elements);
  for (const xmlNode* element : elements) {
    ++out.element_counts[name_of(element)];
    if (name_of(element) != "text") continue;
    out.texts.push_back(
        {content(element), std::stod(attribute(element, "x")), std::stod(attribute(element, "y")),
         std::stod(attribute(element, "font-size")), attribute(element, "text-anchor"),
         attribute(element, "font-family"), attribute(element, "transform")});
  }
  return out;
}

std::string svg_of(const Figure& figure) {
  const auto svg = render_figure(figure, ImageFormat::svg);
  EXPECT_TRUE(svg.ok()) << svg.error().message;
  return svg.ok() ? svg.value() : std::string();
}

TEST(SvgText, KeepsEveryLabelAsATextElementInDejaVuSans) {
  const ParsedSvg svg = read_svg(svg_of(layered_figure("Field & path")));
  ASSERT_TRUE(svg.parsed);
  for (const char* label : {"Field & path", "α = 1 · β = 20", "x [m]", "y [m]", "0", "10",
                            "trajectory", "obstacle", "goal", "U [J]", "a <note> & \"more\""}) {
    EXPECT_NE(svg.find(label), nullptr) << label;
  }
  for (const SvgText& text : svg.texts) EXPECT_EQ(text.family, "DejaVu Sans") << text.text;
  // Cairo outlines glyphs as <symbol>s drawn with <use>: none of either.
  EXPECT_EQ(svg.element_counts.count("symbol"), 0u);
  EXPECT_EQ(svg.element_counts.count("use"), 0u);
  EXPECT_EQ(svg.element_counts.at("image"), 1u);  // the heat map
}

TEST(SvgText, PanelHeadingsKeepTheirDoubleSpaceAndAxisTitlesTheirRotation) {
  const ParsedSvg svg = read_svg(svg_of(metric_figure()));
  ASSERT_TRUE(svg.parsed);
  EXPECT_NE(svg.find("(a)  integrator"), nullptr);
  EXPECT_NE(svg.find("(b)  unicycle"), nullptr);
  EXPECT_NE(svg.find("β/α against path length"), nullptr);
  const SvgText* y_label = svg.find("path length [m]");
  ASSERT_NE(y_label, nullptr);
  EXPECT_EQ(y_label->anchor, "middle");
  EXPECT_EQ(y_label->transform.rfind("rotate(-90 ", 0), 0u) << y_label->transform;
  EXPECT_NE(svg.find("reaches the goal"), nullptr);
  EXPECT_NE(svg.find("stalls"), nullptr);
}

/// The anchors the SVG gives its text are the layout's, to the thousandth of a pt it writes.
TEST(SvgText, AnchorsTextWhereTheLayoutPutsIt) {
  const Figure figure = text_figure();
  const auto font = detail::figure_font_face();
  ASSERT_TRUE(font.ok());
  const MeasureText measure = detail::text_measurer(font.value());
  const FigureLayout layout = layout_figure(figure, measure);
  const ParsedSvg svg = read_svg(svg_of(figure));
  ASSERT_TRUE(svg.parsed);
  const SvgText* title = svg.find(figure.title);
  ASSERT_NE(title, nullptr);
  EXPECT_NEAR(title->x, figure.width / 2, 5e-4);
  EXPECT_NEAR(title->y, *layout.title_baseline, 5e-4);
  EXPECT_EQ(title->anchor, "middle");
  EXPECT_EQ(title->size, layout.typography.title);
  const SvgText* x_label = svg.find("x position [m]");
  ASSERT_NE(x_label, nullptr);
  const AxesLayout& panel = layout.panels[0];
  EXPECT_NEAR(x_label->x, panel.frame.x + panel.frame.width / 2, 5e-4);
  EXPECT_NEAR(x_label->y,
              panel.extent.bottom() -
                  measure(figure.panels[0].x.label, layout.typography.axis_label).descent,
              5e-4);
  const SvgText* tick = svg.find(panel.y_ticks.labels.back(), "end");
  ASSERT_NE(tick, nullptr);
  EXPECT_NEAR(tick->x, panel.frame.x - panel.spacing.tick_length - panel.spacing.tick_label_gap,
              5e-4);
}

TEST(SvgText, GivesTheSameBytesEveryTime) {
  const std::string first = svg_of(metric_figure());
  EXPECT_FALSE(svg_of(layered_figure("something else")).empty());
  EXPECT_EQ(first, svg_of(metric_figure()));
}

// --- the canvas alone --------------------------------------------------------------------

TEST(SvgCanvas, WritesPathsClipsAndStateAsCairoKeepsIt) {
  const auto font = detail::figure_font_face();
  ASSERT_TRUE(font.ok());
  detail::SvgCanvas canvas(100, 50, detail::text_measurer(font.value()));
  canvas.save();
  canvas.rectangle(10, 10, 80, 30);
  canvas.clip();
  canvas.set_color({1, 0, 0, 0.5});
  canvas.set_line_width(1.5);
  canvas.move_to(0, 0);
  canvas.curve_to(10, 0, 20, 10, 20, 20);
  canvas.stroke();
  canvas.restore();
  canvas.new_sub_path();
  canvas.arc(50, 25, 5, 0, 2 * std::numbers::pi);
  canvas.fill();
  const std::string svg = canvas.finish();
  EXPECT_NE(svg.find(R"svg(<clipPath id="clip-1"><path d="M10 10 h80 v30 h-80 Z"/></clipPath>)svg"),
            std::string::npos)
      << svg;
  EXPECT_NE(svg.find(R"svg(<g clip-path="url(#clip-1)">)svg"
                     "\n"
                     R"svg(<path d="M0 0 C10 0 20 10 20 20" fill="none" stroke="#ff0000" )svg"
                     R"svg(stroke-opacity="0.5" stroke-width="1.5"/>)svg"
                     "\n</g>"),
            std::string::npos)
      << svg;
  // Restored: black, unclipped; a full turn in four quarter arcs from (55, 25).
  EXPECT_NE(svg.find(R"svg(<path d="M55 25 A5 5 0 0 1 50 30 A5 5 0 0 1 45 25 )svg"
                     R"svg(A5 5 0 0 1 50 20 A5 5 0 0 1 55 25" fill="#000000"/>)svg"),
            std::string::npos)
      << svg;
  EXPECT_TRUE(read_svg(svg).parsed);
}

// --- rasterised by librsvg, against Cairo's PNG -----------------------------------------

#ifdef APFIELD_RSVG_CONVERT

using SvgRaster = testing::TemporaryDirectoryTest;

constexpr double kDpi = 100.0;

/// Writes the figure's Cairo PNG and its SVG rasterised by rsvg-convert at the same size.
void rasterise(const Figure& figure, const std::filesystem::path& cairo_png,
               const std::filesystem::path& svg_png) {
  const auto png = render_figure(figure, ImageFormat::png, kDpi);
  ASSERT_TRUE(png.ok()) << png.error().message;
  std::ofstream(cairo_png, std::ios::binary) << png.value();
  const std::filesystem::path svg = svg_png.parent_path() / (svg_png.stem().string() + ".svg");
  std::ofstream(svg, std::ios::binary) << svg_of(figure);
  const std::string command = std::string(APFIELD_RSVG_CONVERT) + " --dpi-x " +
                              std::to_string(kDpi) + " --dpi-y " + std::to_string(kDpi) +
                              " --format png --output '" + svg_png.string() + "' '" + svg.string() +
                              "'";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
}

testing::Pixels read_pixels(const std::filesystem::path& path) {
  return testing::decode_png(testing::read_file(path));
}

/// The test figures are multiples of 18 pt a side, whole pixels at 100 dpi, so that Cairo and
/// librsvg (which round a fraction of a pixel differently) give images of one size.
/// The SVG, rasterised, looks like Cairo's PNG: matplotlib's RMS over RGB (0-255) at most
/// `rms`, and at most `ratio` of the pixels further apart than pixelmatch's threshold 0.1 and not
/// anti-aliasing. Text is drawn by Pango in librsvg and by Cairo's own glyph code, so their edges
/// differ by a grey level here and there; that is all the tolerance allows.
void expect_close(const Figure& figure, const std::filesystem::path& dir, double rms,
                  double ratio) {
  const std::filesystem::path cairo_png = dir / "cairo.png";
  const std::filesystem::path svg_png = dir / "svg.png";
  rasterise(figure, cairo_png, svg_png);
  const CompareTolerance tolerance{
      .rms = rms, .max_diff_pixels = 1u << 31, .max_diff_ratio = ratio};
  const auto comparison = compare_png_files(cairo_png, svg_png, tolerance, dir / "diff.png");
  ASSERT_TRUE(comparison.ok()) << comparison.error().message;
  EXPECT_TRUE(comparison.value().passed)
      << comparison_line(figure.title, comparison.value(), tolerance);
}

/// The smallest pixel box holding every pixel darker than mid-grey in `region` (pt), or an empty
/// box (left > right) when there is none.
struct PixelBox {
  int left = 1 << 30, top = 1 << 30, right = -1, bottom = -1;
};

PixelBox ink_box(const testing::Pixels& pixels, const Rect& region) {
  const double scale = kDpi / 72.0;
  PixelBox box;
  const int x0 = std::max(0, static_cast<int>(std::floor(region.x * scale)));
  const int y0 = std::max(0, static_cast<int>(std::floor(region.y * scale)));
  const int x1 = std::min(pixels.width - 1, static_cast<int>(std::ceil(region.right() * scale)));
  const int y1 = std::min(pixels.height - 1, static_cast<int>(std::ceil(region.bottom() * scale)));
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x) {
      const testing::Rgb rgb = pixels.at({x + 0.5, y + 0.5});
      const int darkest = std::min({rgb[0], rgb[1], rgb[2]});
      if (darkest >= 128) continue;
      box = {std::min(box.left, x), std::min(box.top, y), std::max(box.right, x),
             std::max(box.bottom, y)};
    }
  }
  return box;
}

/// Text lands where Cairo puts it: in a region holding one label and nothing else, the box of
/// its dark pixels in librsvg's rendering is within one pixel of Cairo's, edge by edge.
TEST_F(SvgRaster, TextLandsWithinAPixelOfCairos) {
  const Figure figure = text_figure();
  rasterise(figure, dir_ / "cairo.png", dir_ / "svg.png");
  const testing::Pixels cairo = read_pixels(dir_ / "cairo.png");
  const testing::Pixels svg = read_pixels(dir_ / "svg.png");
  ASSERT_EQ(cairo.width, svg.width);
  ASSERT_EQ(cairo.height, svg.height);
  const auto font = detail::figure_font_face();
  ASSERT_TRUE(font.ok());
  const MeasureText measure = detail::text_measurer(font.value());
  const FigureLayout layout = layout_figure(figure, measure);
  const AxesLayout& panel = layout.panels[0];
  const Typography& type = layout.typography;
  auto line = [&](const std::string& text, double size, double centre, double baseline) {
    const TextSize extent = measure(text, size);
    return Rect{centre - extent.width / 2 - 2, baseline - extent.ascent - 1, extent.width + 4,
                extent.height() + 2};
  };
  const TextSize y_label = measure(figure.panels[0].y.label, type.axis_label);
  const TextSize x_label = measure(figure.panels[0].x.label, type.axis_label);
  const std::map<std::string, Rect> regions{
      {"title", line(figure.title, type.title, figure.width / 2, *layout.title_baseline)},
      {"subtitle",
       line(figure.subtitle, type.subtitle, figure.width / 2, *layout.subtitle_baseline)},
      {"x label",
       line(figure.panels[0].x.label, type.axis_label, panel.frame.x + panel.frame.width / 2,
            panel.extent.bottom() - x_label.descent)},
      {"y label (rotated)",
       {panel.extent.x - 1, panel.frame.y + panel.frame.height / 2 - y_label.width / 2 - 2,
        y_label.height() + 1, y_label.width + 4}},
  };
  for (const auto& [name, region] : regions) {
    const PixelBox expected = ink_box(cairo, region);
    const PixelBox actual = ink_box(svg, region);
    ASSERT_LE(expected.left, expected.right) << name << ": Cairo drew nothing there";
    EXPECT_LE(std::abs(actual.left - expected.left), 1) << name;
    EXPECT_LE(std::abs(actual.right - expected.right), 1) << name;
    EXPECT_LE(std::abs(actual.top - expected.top), 1) << name;
    EXPECT_LE(std::abs(actual.bottom - expected.bottom), 1) << name;
  }
}

// Measured: RMS 9.5, 0.54 % of the pixels; all of it at glyph edges (Pango hints, Cairo does not).
TEST_F(SvgRaster, LayeredFigureMatchesCairosPng) {
  expect_close(layered_figure("Field and path"), dir_, 10.5, 0.007);
}

// Without its category map: librsvg 2.54 ignores image-rendering and smooths the map's twelve
// large cells into each other, which viewers that honour it (browsers, Inkscape) do not.
TEST_F(SvgRaster, MetricFigureMatchesCairosPng) {
  Figure figure = metric_figure();
  for (Axes& axes : figure.panels) axes.layers.erase(axes.layers.begin());
  expect_close(figure, dir_, 9, 0.006);  // measured: RMS 8.2, 0.44 %
}

#else

TEST(SvgRaster, NeedsRsvgConvert) {
  GTEST_SKIP() << "rsvg-convert not found (scripts/setup installs it)";
}

#endif

}  // namespace
}  // namespace apfield
