#include <gtest/gtest.h>

#include "apfield/figure/marks.h"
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
  show: [potential, contours, obstacles, path, pose, critical_points]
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
  EXPECT_TRUE(spec.shows(FigureElement::critical_points));
  EXPECT_FALSE(spec.shows(FigureElement::field));
  EXPECT_EQ(spec.field_spacing, 0.5);
  EXPECT_EQ(spec.contour_levels, 8);
  EXPECT_EQ(spec.legend, LegendPlacement::outside);
  EXPECT_FALSE(spec.parameters);
}

TEST(FigureSection, ReadsTheDistanceHeatMap) {
  const auto document = parse_with_figure("  show: [distance, obstacles, path]\n");
  ASSERT_TRUE(document.ok()) << to_string(document.error());
  EXPECT_TRUE(document.value().figure.shows(FigureElement::distance));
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
  ASSERT_TRUE(d.figure.varied_numbers);
  EXPECT_EQ(d.figure.varied_numbers->label, "β");
  EXPECT_EQ(d.figure.varied_numbers->values, (std::vector<double>{1, 5, 20}));
}

// What a colour bar of the runs needs: the numbers, and the parameter with its unit.
TEST(FigureSection, VaryOfNumbersKeepsThemWithTheParameterAndItsUnit) {
  const auto document = parse_with_figure(R"(  vary: {key: simulation.dt, values: [0.01, 0.02]}
)");
  ASSERT_TRUE(document.ok()) << to_string(document.error());
  const std::optional<VariedNumbers>& numbers = document.value().figure.varied_numbers;
  ASSERT_TRUE(numbers);
  EXPECT_EQ(numbers->label, "dt [s]");
  EXPECT_EQ(numbers->values, (std::vector<double>{0.01, 0.02}));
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
  EXPECT_FALSE(document.value().figure.varied_numbers);  // points keep their legend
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
        BadFigure{"footprint_of_a_point_robot", "  show: [path, footprint]\n", 9,
                  "figure.show: 'footprint' draws the band the robot's disc sweeps, but this "
                  "robot is a point (robot.radius is 0)"},
        BadFigure{"distance_and_potential", "  show: [potential, distance]\n", 9, "one colour bar"},
        BadFigure{"distance_on_a_surface", "  kind: surface\n  show: [distance]\n", 10,
                  "figure.show: 'distance' is drawn on maps, not on a surface"},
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

TEST(FigureSection, ReadsAnnotations) {
  const auto document = parse_with_figure(R"(  axes: false
  annotations:
    - {arrow: {from: [1, 1], to: [3, 2]}, label: "P - P_{obs}", label_at: head, side: above}
    - {point: [5, 5], label: "P_{obs}", color: "#ff8000"}
    - {point: [2, 1], mark: robot}
    - {dimension: {from: [1, 1], to: [1, 3], offset: 0.5}, label: "d_{obs}"}
    - {text: "x^2", at: [8, 8], side: left}
)");
  ASSERT_TRUE(document.ok()) << to_string(document.error());
  const FigureSpec& spec = document.value().figure;
  EXPECT_FALSE(spec.axes);
  ASSERT_EQ(spec.annotations.size(), 5u);
  const Annotation& arrow = spec.annotations[0];
  EXPECT_EQ(std::get<AnnotationArrow>(arrow.shape).to, Vec2(3, 2));
  EXPECT_EQ(arrow.label, (RichText{{"P - P", Script::normal}, {"obs", Script::subscript}}));
  EXPECT_EQ(arrow.label_at, Vec2(3, 2));
  EXPECT_EQ(arrow.side, LabelSide::above);
  EXPECT_EQ(spec.annotations[1].color, (Color{1.0, 128 / 255.0, 0.0}));
  const auto& robot = std::get<AnnotationPoint>(spec.annotations[2].shape);
  EXPECT_EQ(robot.shape, mark_style(Mark::robot).shape);
  EXPECT_EQ(robot.fill, mark_style(Mark::robot).fill);
  const auto& dimension = std::get<AnnotationDimension>(spec.annotations[3].shape);
  EXPECT_EQ(dimension.offset, 0.5);
  EXPECT_FALSE(spec.annotations[3].label_at.has_value());  // the dimension line's middle
  EXPECT_EQ(std::get<AnnotationText>(spec.annotations[4].shape).at, Vec2(8, 8));
  EXPECT_EQ(spec.annotations[4].label,
            (RichText{{"x", Script::normal}, {"2", Script::superscript}}));
}

TEST(FigureSection, ReadsAnInset) {
  const auto document =
      parse_with_figure("  inset: {region: [5, 7, 5, 6.5], corner: lower_left}\n");
  ASSERT_TRUE(document.ok()) << to_string(document.error());
  const std::optional<Inset>& inset = document.value().figure.inset;
  ASSERT_TRUE(inset.has_value());
  EXPECT_EQ(inset->x_min, 5);
  EXPECT_EQ(inset->x_max, 7);
  EXPECT_EQ(inset->y_min, 5);
  EXPECT_EQ(inset->y_max, 6.5);
  EXPECT_EQ(inset->corner, Corner::lower_left);
  const auto default_corner = parse_with_figure("  inset: {region: [5, 7, 5, 7]}\n");
  ASSERT_TRUE(default_corner.ok()) << to_string(default_corner.error());
  EXPECT_EQ(default_corner.value().figure.inset->corner, Corner::upper_right);
}

struct BadPlace {
  const char* name;
  std::string figure;
  int line;
  int column;
  const char* message;
};

void PrintTo(const BadPlace& bad, std::ostream* out) { *out << bad.name; }

class AnnotationAndInsetError : public ::testing::TestWithParam<BadPlace> {};

TEST_P(AnnotationAndInsetError, NamesTheFileLineColumnAndProblem) {
  const auto document = parse_with_figure(GetParam().figure);
  ASSERT_FALSE(document.ok());
  EXPECT_EQ(document.error().kind, ErrorKind::bad_input);
  ASSERT_TRUE(document.error().location) << document.error().message;
  EXPECT_EQ(document.error().location->file, "f.yaml");
  EXPECT_EQ(document.error().location->line, GetParam().line) << document.error().message;
  EXPECT_EQ(document.error().location->column, GetParam().column) << document.error().message;
  EXPECT_NE(document.error().message.find(GetParam().message), std::string::npos)
      << document.error().message;
}

INSTANTIATE_TEST_SUITE_P(
    Schema, AnnotationAndInsetError,
    ::testing::Values(
        BadPlace{"not_a_list", "  annotations: {text: a}\n", 9, 16, "expected a list"},
        BadPlace{"no_kind", "  annotations:\n    - {label: a}\n", 10, 7,
                 "give one of arrow, point, dimension or text"},
        BadPlace{"two_kinds", "  annotations:\n    - {point: [1, 1], text: a, at: [1, 1]}\n", 10, 7,
                 "not two"},
        BadPlace{"key_of_another_kind", "  annotations:\n    - {point: [1, 1], label_at: head}\n",
                 10, 23, "figure.annotations[0].label_at: unknown key"},
        BadPlace{"unclosed_group", "  annotations:\n    - {point: [1, 1], label: \"P_{obs\"}\n", 10,
                 30, "character 3: this '{' is never closed"},
        BadPlace{"nested_group", "  annotations:\n    - {text: \"a_{b_{c}}\", at: [1, 1]}\n", 10,
                 14, "groups do not nest"},
        BadPlace{"dangling_script", "  annotations:\n    - {text: x_, at: [1, 1]}\n", 10, 14,
                 "'_' needs a character or a {group}"},
        BadPlace{"arrow_of_no_length",
                 "  annotations:\n    - {arrow: {from: [1, 1], to: [1, 1]}}\n", 10, 15,
                 "from and to are the same point"},
        BadPlace{"arrow_without_to", "  annotations:\n    - {arrow: {from: [1, 1]}}\n", 10, 15,
                 "missing required key 'to'"},
        BadPlace{"bad_label_at",
                 "  annotations:\n    - {arrow: {from: [1, 1], to: [2, 2]}, label_at: top}\n", 10,
                 53, "'top' is not one of tail, middle, head"},
        BadPlace{"bad_side", "  annotations:\n    - {point: [1, 1], side: north}\n", 10, 29,
                 "figure.annotations[0].side: 'north' is not one of"},
        BadPlace{"bad_mark", "  annotations:\n    - {point: [1, 1], mark: home}\n", 10, 29,
                 "'home' is not one of start, goal"},
        BadPlace{"bad_color", "  annotations:\n    - {point: [1, 1], color: red}\n", 10, 30,
                 "expected a colour as \"#rrggbb\""},
        BadPlace{"text_without_at", "  annotations:\n    - {text: a}\n", 10, 7,
                 "missing required key 'at'"},
        BadPlace{"dimension_offset_text",
                 "  annotations:\n    - {dimension: {from: [0, 0], to: [1, 0], offset: far}}\n", 10,
                 54, "figure.annotations[0].dimension.offset: expected a number"},
        BadPlace{"inset_without_region", "  inset: {corner: upper_left}\n", 9, 10,
                 "missing required key 'region'"},
        BadPlace{"inset_region_reversed", "  inset: {region: [7, 5, 5, 7]}\n", 9, 19,
                 "x_min < x_max"},
        BadPlace{"inset_region_outside", "  inset: {region: [9, 11, 5, 7]}\n", 9, 19,
                 "within the workspace"},
        BadPlace{"inset_region_too_large", "  inset: {region: [1, 9, 1, 9]}\n", 9, 19,
                 "at most a quarter"},
        BadPlace{"inset_bad_corner", "  inset: {region: [5, 7, 5, 7], corner: top}\n", 9, 41,
                 "'top' is not one of upper_left, upper_right"},
        BadPlace{"inset_on_a_surface", "  kind: surface\n  inset: {region: [5, 7, 5, 7]}\n", 10, 10,
                 "figure.inset: is drawn on maps"}),
    [](const ::testing::TestParamInfo<BadPlace>& param_info) {
      return std::string(param_info.param.name);
    });

}  // namespace
}  // namespace apfield
