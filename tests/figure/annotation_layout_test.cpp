#include "apfield/figure/annotation_layout.h"

#include "support/fake_text.h"
#include <gtest/gtest.h>

namespace apfield {
namespace {

using testing::fake_measure;

RichText parsed(std::string_view markup) {
  auto text = parse_rich_text(markup);
  EXPECT_TRUE(text.ok()) << markup;
  return text.ok() ? text.value() : RichText{};
}

std::size_t error_offset(std::string_view markup) {
  auto text = parse_rich_text(markup);
  EXPECT_FALSE(text.ok()) << markup;
  return text.ok() ? 0 : text.error().offset;
}

TEST(ParseRichText, ReadsGroupsSingleCharactersAndEscapes) {
  EXPECT_EQ(parsed("P_{obs}"), (RichText{{"P", Script::normal}, {"obs", Script::subscript}}));
  EXPECT_EQ(parsed("x^2 + y_i"), (RichText{{"x", Script::normal},
                                           {"2", Script::superscript},
                                           {" + y", Script::normal},
                                           {"i", Script::subscript}}));
  EXPECT_EQ(
      parsed("d_{obs}^{2}"),
      (RichText{{"d", Script::normal}, {"obs", Script::subscript}, {"2", Script::superscript}}));
  EXPECT_EQ(parsed("R_ρ"), (RichText{{"R", Script::normal}, {"ρ", Script::subscript}}));
  EXPECT_EQ(parsed("a\\_b \\{c\\}"), (RichText{{"a_b {c}", Script::normal}}));
  EXPECT_EQ(plain_text(parsed("P_{obs} - x^2")), "Pobs - x2");
  EXPECT_TRUE(parsed("").empty());
}

TEST(ParseRichText, RefusesBrokenMarkupWhereItBreaks) {
  EXPECT_EQ(error_offset("P_{obs"), 2u);     // the '{' never closed
  EXPECT_EQ(error_offset("a}"), 1u);         // a brace outside a group
  EXPECT_EQ(error_offset("x_"), 1u);         // nothing to lower
  EXPECT_EQ(error_offset("a_{b_{c}}"), 4u);  // groups do not nest
  EXPECT_EQ(error_offset("a_{}"), 2u);       // an empty group
  EXPECT_EQ(error_offset("a\\b"), 1u);       // not an escape
  EXPECT_EQ(error_offset("a__b"), 2u);       // a script of a script marker
}

TEST(LayoutRichText, SetsASubscriptSmallerAndLowerAfterTheNormalText) {
  const double size = 10.0;
  const RichTextLayout label = layout_rich_text(parsed("P_{obs}"), size, fake_measure);
  ASSERT_EQ(label.runs.size(), 2u);
  EXPECT_EQ(label.runs[0].baseline, 0.0);
  EXPECT_EQ(label.runs[0].size, size);
  EXPECT_DOUBLE_EQ(label.runs[1].x, fake_measure("P", size).width);
  EXPECT_LT(label.runs[1].size, size);
  EXPECT_GT(label.runs[1].baseline, 0.0);  // lowered (page y grows downwards)
  // The subscript measures narrower than the same letters in normal script.
  EXPECT_LT(label.width - label.runs[1].x, fake_measure("obs", size).width);
  EXPECT_LT(label.width, fake_measure("Pobs", size).width);
  EXPECT_GT(label.descent, fake_measure("P", size).descent);
}

TEST(LayoutRichText, RaisesASuperscript) {
  const RichTextLayout label = layout_rich_text(parsed("x^2"), 10.0, fake_measure);
  ASSERT_EQ(label.runs.size(), 2u);
  EXPECT_LT(label.runs[1].baseline, 0.0);
  EXPECT_GT(label.ascent, fake_measure("x", 10.0).ascent);
}

AxesLayout square_layout() {
  AxesLayout layout;
  layout.frame = {0, 0, 100, 100};
  layout.x_min = layout.y_min = 0;
  layout.x_max = layout.y_max = 10;
  return layout;
}

TEST(PlaceAnnotations, AnArrowEndsInAHeadAtItsTipWithTheLabelToItsLeft) {
  const Annotations layer{
      .items = {{.shape = AnnotationArrow{{1, 5}, {9, 5}}, .label = parsed("v")}}};
  const AxesLayout layout = square_layout();
  const AnnotationShapes shapes = place_annotations(layer, layout, fake_measure);
  ASSERT_EQ(shapes.heads.size(), 1u);
  EXPECT_EQ(shapes.heads[0].corners[0], layout.to_page({9, 5}));
  ASSERT_EQ(shapes.segments.size(), 1u);
  EXPECT_EQ(shapes.segments[0].from, layout.to_page({1, 5}));
  EXPECT_LT(shapes.segments[0].to.x(), 90.0);  // the shaft stops inside the head
  ASSERT_EQ(shapes.labels.size(), 1u);
  // Left of a rightward arrow is above it, centred on its middle.
  EXPECT_LT(shapes.labels[0].box.bottom(), 50.0);
  EXPECT_NEAR(shapes.labels[0].box.x + shapes.labels[0].box.width / 2, 50.0, 1e-9);
}

TEST(PlaceAnnotations, ADimensionLineHasTwoHeadsExtensionLinesAndItsLabelOnItsSide) {
  const Annotations layer{
      .items = {{.shape = AnnotationDimension{{2, 2}, {8, 2}, -1.0}, .label = parsed("d_{obs}")}}};
  const AxesLayout layout = square_layout();
  const AnnotationShapes shapes = place_annotations(layer, layout, fake_measure);
  ASSERT_EQ(shapes.heads.size(), 2u);
  EXPECT_EQ(shapes.heads[0].corners[0], layout.to_page({8, 1}));
  EXPECT_EQ(shapes.heads[1].corners[0], layout.to_page({2, 1}));
  ASSERT_EQ(shapes.segments.size(), 3u);  // two extension lines and the dimension line
  ASSERT_EQ(shapes.labels.size(), 1u);
  EXPECT_GT(shapes.labels[0].box.y, layout.to_page({5, 1}).y());  // below: the offset's side
}

TEST(PlaceAnnotations, APointCarriesItsGlyphAndALabelAboveRight) {
  const Annotations layer{
      .items = {
          {.shape = AnnotationPoint{.at = {5, 5}, .shape = MarkerShape::triangle, .size = 9},
           .label = parsed("P")},
          {.shape = AnnotationText{{2, 8}}, .label = parsed("note"), .side = LabelSide::left}}};
  const AxesLayout layout = square_layout();
  const AnnotationShapes shapes = place_annotations(layer, layout, fake_measure);
  ASSERT_EQ(shapes.points.size(), 1u);
  EXPECT_EQ(shapes.points[0].shape, MarkerShape::triangle);
  EXPECT_EQ(shapes.points[0].fill, layer.items[0].color);
  ASSERT_EQ(shapes.labels.size(), 2u);
  EXPECT_GT(shapes.labels[0].box.x, 50.0);
  EXPECT_LT(shapes.labels[0].box.bottom(), 50.0);
  EXPECT_LT(shapes.labels[1].box.right(), layout.to_page({2, 8}).x());
}

}  // namespace
}  // namespace apfield
