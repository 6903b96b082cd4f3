#include <gtest/gtest.h>

#include "apfield/io/scenario_file.h"

namespace apfield {
namespace {

const std::string kScenario = R"(workspace: [0, 10, 0, 10]
goal: [6, 6]
obstacles:
  - {center: [5, 5], radius: 0.2}
robot:
  model: unicycle
  start: {position: [2, 1], speed: 1, heading: 0.785}
)";

Result<ScenarioDocument, Error> parse_with_figure(const std::string& figure) {
  return parse_scenario_document(kScenario + "figure:\n" + figure, "f.yaml");
}

TEST(FigureSection, DefaultsToTheFieldObstaclesMarkersAndPath) {
  const auto document = parse_scenario_document(kScenario, "f.yaml");
  ASSERT_TRUE(document.ok()) << to_string(document.error());
  const FigureSpec& spec = document.value().figure;
  EXPECT_TRUE(spec.shows(FigureElement::field));
  EXPECT_TRUE(spec.shows(FigureElement::path));
  EXPECT_FALSE(spec.shows(FigureElement::potential));
  EXPECT_EQ(spec.formats, std::vector{ImageFormat::png});
  EXPECT_TRUE(std::holds_alternative<SingleRun>(document.value().study));
}

TEST(FigureSection, ReadsEveryKey) {
  const auto document = parse_with_figure(R"(  title: Custom
  caption: A caption.
  size: [1000, 600]
  dpi: 150
  formats: [svg, pdf]
  show: [potential, contours, obstacles, path, pose]
  field: {spacing: 0.5}
  contours: 8
  legend: outside
  parameters: false
)");
  ASSERT_TRUE(document.ok()) << to_string(document.error());
  const FigureSpec& spec = document.value().figure;
  EXPECT_EQ(spec.title, "Custom");
  EXPECT_EQ(spec.caption, "A caption.");
  ASSERT_TRUE(spec.size.has_value());
  EXPECT_EQ((*spec.size)[0].value, 1000.0);
  EXPECT_EQ((*spec.size)[0].unit, LengthUnit::px);
  EXPECT_EQ((*spec.size)[1].value, 600.0);
  EXPECT_EQ(spec.dpi, 150.0);
  EXPECT_EQ(spec.style, StyleName::screen);
  EXPECT_EQ(spec.formats, (std::vector{ImageFormat::svg, ImageFormat::pdf}));
  EXPECT_TRUE(spec.shows(FigureElement::pose));
  EXPECT_FALSE(spec.shows(FigureElement::field));
  EXPECT_EQ(spec.field_spacing, 0.5);
  EXPECT_EQ(spec.contour_levels, 8);
  EXPECT_EQ(spec.legend, LegendPlacement::outside);
  EXPECT_FALSE(spec.parameters);
}

TEST(FigureSection, ReadsPhysicalSizesInEveryUnit) {
  struct Case {
    std::string size;
    double width_px;
    double height_px;
  };
  for (const Case& c :
       {Case{"[3.5in, 3in]", 1050, 900}, Case{"[89mm, 80mm]", 89 / 25.4 * 300, 80 / 25.4 * 300},
        Case{"[252pt, 216pt]", 1050, 900}, Case{"[1050, 900]", 1050, 900}}) {
    const auto document = parse_with_figure("  dpi: 300\n  size: " + c.size + "\n");
    ASSERT_TRUE(document.ok()) << c.size << ": " << to_string(document.error());
    const FigurePage page = figure_page(document.value().figure, PageShape::square);
    EXPECT_NEAR(page.width_px(), c.width_px, 1e-9) << c.size;
    EXPECT_NEAR(page.height_px(), c.height_px, 1e-9) << c.size;
    EXPECT_EQ(page.dpi, 300.0);
  }
}

TEST(FigureSection, ReadsAStyle) {
  for (const FigureStyle& style : kFigureStyles) {
    const auto document = parse_with_figure("  style: " + std::string(style.key) + "\n");
    ASSERT_TRUE(document.ok()) << to_string(document.error());
    EXPECT_EQ(document.value().figure.style, style.name);
    EXPECT_EQ(document.value().figure.raster_dpi(), style.dpi);
  }
}

TEST(FigureSection, ReadsASurfaceView) {
  const auto document = parse_with_figure(R"(  kind: surface
  view: {azimuth: 120, elevation: 45, projection: perspective}
  surface: {resolution: 150, cap: 2.5}
)");
  ASSERT_TRUE(document.ok()) << to_string(document.error());
  const FigureSpec& spec = document.value().figure;
  EXPECT_EQ(spec.kind, FigureKind::surface);
  EXPECT_EQ(spec.view.azimuth, 120.0);
  EXPECT_EQ(spec.view.elevation, 45.0);
  EXPECT_TRUE(spec.view.perspective);
  EXPECT_EQ(spec.view.resolution, 150);
  EXPECT_EQ(spec.view.cap, 2.5);
}

TEST(FigureSection, VaryReadsOneScenarioPerValue) {
  const auto document = parse_with_figure(R"(  vary:
    key: potential.repulsive.weight
    name: β
    values: [1, 5, 20]
    layout: panels
)");
  ASSERT_TRUE(document.ok()) << to_string(document.error());
  const ScenarioDocument& d = document.value();
  const auto& varied = std::get<VariedRuns>(d.study);
  ASSERT_EQ(varied.runs.size(), 3u);
  EXPECT_EQ(varied.varied_key, "potential.repulsive.weight");
  EXPECT_EQ(varied.runs[2].label, "β = 20");
  EXPECT_EQ(std::get<InverseRepulsion>(varied.runs[2].scenario.simulation.field.terms[1]).weight,
            20.0);
  EXPECT_EQ(std::get<InverseRepulsion>(d.scenario.simulation.field.terms[1]).weight, 1.0);
  EXPECT_EQ(d.figure.layout, VariationLayout::panels);
}

TEST(FigureSection, VaryNamesTheParameterAsTheParameterLineDoes) {
  const auto document = parse_scenario_document(kScenario + R"(potential:
  repulsive: {shape: khatib, weight: 20, influence: 2}
figure:
  vary: {key: potential.repulsive.weight, values: [1, 5]}
)",
                                                "f.yaml");
  ASSERT_TRUE(document.ok()) << to_string(document.error());
  EXPECT_EQ(std::get<VariedRuns>(document.value().study).runs[1].label, "η = 5");
}

TEST(FigureSection, VaryReachesIntoLists) {
  const auto document = parse_with_figure(R"(  vary:
    key: obstacles[0].center
    values: [[4, 4], [3, 3]]
    labels: [first, second]
)");
  ASSERT_TRUE(document.ok()) << to_string(document.error());
  const auto& runs = std::get<VariedRuns>(document.value().study).runs;
  EXPECT_EQ(runs[1].scenario.simulation.field.environment.obstacles[0].center, Vec2(3, 3));
  EXPECT_EQ(runs[1].label, "second");
}

struct BadFigure {
  const char* name;
  std::string figure;
  int line;
  const char* message;
};

void PrintTo(const BadFigure& bad, std::ostream* out) { *out << bad.name; }

class FigureSectionError : public ::testing::TestWithParam<BadFigure> {};

TEST_P(FigureSectionError, NamesTheLineAndProblem) {
  const auto document = parse_with_figure(GetParam().figure);
  ASSERT_FALSE(document.ok());
  ASSERT_TRUE(document.error().location) << document.error().message;
  EXPECT_EQ(document.error().location->line, GetParam().line) << document.error().message;
  EXPECT_NE(document.error().message.find(GetParam().message), std::string::npos)
      << document.error().message;
}

// kScenario has 7 lines; `figure:` is line 8, so the section's first line is 9.
INSTANTIATE_TEST_SUITE_P(
    Schema, FigureSectionError,
    ::testing::Values(
        BadFigure{"unknown_key", "  colour: red\n", 9, "figure.colour: unknown key"},
        BadFigure{"unknown_layer", "  show: [field, heatmap]\n", 9,
                  "figure.show[1]: 'heatmap' is not one of field, potential"},
        BadFigure{"bad_format", "  formats: [png, jpeg]\n", 9,
                  "figure.formats[1]: 'jpeg' is not one of png, svg, pdf"},
        BadFigure{"size_too_small", "  size: [100, 800]\n", 9, "from 200 to 10000"},
        BadFigure{"size_one_side", "  size: [3in]\n", 9, "expected [width, height]"},
        BadFigure{"size_unknown_unit", "  size: [3.5cm, 3in]\n", 9,
                  "figure.size[0]: expected a number of pixels or a positive length in in, mm"},
        BadFigure{"size_not_a_length", "  size: [3.5in, wide]\n", 9,
                  "figure.size[1]: expected a number of pixels or a positive length"},
        BadFigure{"size_physical_too_small", "  size: [0.5in, 3in]\n", 9, "from 1 in to 40 in"},
        BadFigure{"size_too_many_pixels", "  dpi: 1200\n  size: [20in, 3in]\n", 10,
                  "is 24000 px at 1200 dpi, more than 10000"},
        BadFigure{"style_unknown", "  style: poster\n", 9,
                  "figure.style: 'poster' is not one of screen, paper, slides"},
        BadFigure{"two_colour_bars", "  show: [potential, path]\n  path: {color: time}\n", 9,
                  "one colour bar"},
        BadFigure{"too_many_arrows", "  field: {spacing: 0.01}\n", 9,
                  "more than the limit of 40000"},
        BadFigure{"vary_without_values", "  vary: {key: simulation.dt}\n", 9,
                  "missing required key 'values'"},
        BadFigure{"vary_bad_key", "  vary: {key: '1abc', values: [1, 2]}\n", 9,
                  "is not a key path"},
        BadFigure{"vary_unknown_key", "  vary: {key: robot.wheels.left, values: [1, 2]}\n", 9,
                  "robot.wheels: unknown key"},
        BadFigure{"vary_into_a_number", "  vary: {key: goal.x, values: [1, 2]}\n", 9,
                  "'goal.x' does not name a value in this scenario"},
        BadFigure{"vary_past_end", "  vary: {key: 'obstacles[3].radius', values: [1, 2]}\n", 9,
                  "indexes past the end"},
        BadFigure{"vary_labels_count",
                  "  vary: {key: simulation.dt, values: [0.1, 0.2], labels: [a]}\n", 9,
                  "one label per value"},
        BadFigure{"surface_elevation", "  kind: surface\n  view: {elevation: 100}\n", 10,
                  "figure.view.elevation: must be from -90 to 90 degrees"},
        BadFigure{"surface_resolution", "  kind: surface\n  surface: {resolution: 5000}\n", 10,
                  "5000 is more than the limit of 400"},
        BadFigure{"surface_kind", "  kind: cube\n", 9, "'cube' is not one of map, surface"},
        BadFigure{"surface_with_vary",
                  "  kind: surface\n  vary: {key: simulation.dt, values: [0.1, 0.2]}\n", 9,
                  "a surface figure draws one run"},
        BadFigure{"vary_bad_value",
                  "  vary:\n    key: obstacles[0].radius\n    values: [0.1, -1]\n", 11,
                  "obstacles[0].radius: must be >= 0, got -1"},
        // A problem the value makes elsewhere is reported at the key, not at line 1, column 1,
        // where every node of the varied copy claims to be.
        BadFigure{"vary_moves_a_disc_onto_the_goal",
                  "  vary:\n    key: obstacles[0].center\n    values: [[3, 3], [6, 6]]\n", 10,
                  "'obstacles[0].center' leads to an invalid scenario: goal: (6, 6) is inside "
                  "obstacles[0]"}),
    [](const ::testing::TestParamInfo<BadFigure>& param_info) {
      return std::string(param_info.param.name);
    });

}  // namespace
}  // namespace apfield
