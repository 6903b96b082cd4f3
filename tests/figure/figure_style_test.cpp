#include "apfield/figure/figure_style.h"

#include <gtest/gtest.h>

#include "apfield/figure/figure_builder.h"
#include "apfield/figure/figure_layout.h"

namespace apfield {
namespace {

TEST(FigureStyles, AreInTheOrderOfTheirNamesAndReadBackByKey) {
  for (std::size_t i = 0; i < kFigureStyles.size(); ++i) {
    EXPECT_EQ(static_cast<std::size_t>(kFigureStyles[i].name), i);
    EXPECT_EQ(style_named(kFigureStyles[i].key), kFigureStyles[i].name);
  }
  EXPECT_EQ(style_named("poster"), std::nullopt);
  EXPECT_EQ(style_keys(), "screen, paper, slides");
}

TEST(FigureStyles, ScreenIsTheFiguresAsTheyHaveAlwaysBeen) {
  const FigureStyle& screen = figure_style(StyleName::screen);
  EXPECT_EQ(screen.typography.title, Typography{}.title);
  EXPECT_EQ(screen.typography.tick_label, Typography{}.tick_label);
  EXPECT_EQ(screen.dpi, 100.0);
  // Bit for bit the pages of 800 x 800 px, and 1500 x 760 px beside a sweep, at 100 dpi.
  const FigurePage page = figure_page(FigureSpec{}, PageShape::square);
  EXPECT_EQ(page.width, 800 * 72.0 / 100);
  EXPECT_EQ(page.height, 800 * 72.0 / 100);
  const FigurePage wide = figure_page(FigureSpec{}, PageShape::wide);
  EXPECT_EQ(wide.width, 1500 * 72.0 / 100);
  EXPECT_EQ(wide.height, 760 * 72.0 / 100);
  // Its spacing is the layout's own, unscaled.
  const Spacing spacing = spacing_for(screen.typography);
  EXPECT_EQ(spacing.tick_length, Spacing{}.tick_length);
  EXPECT_EQ(spacing.legend_symbol_width, Spacing{}.legend_symbol_width);
}

TEST(FigureStyles, PaperIsAJournalColumnAt300Dpi) {
  const FigureStyle& paper = figure_style(StyleName::paper);
  EXPECT_EQ(paper.typography.title, 9.0);
  EXPECT_EQ(paper.typography.axis_label, 8.0);
  EXPECT_EQ(paper.typography.tick_label, 8.0);
  const FigureSpec spec{.style = StyleName::paper};
  const FigurePage page = figure_page(spec, PageShape::square);
  EXPECT_DOUBLE_EQ(page.width, 3.5 * 72);
  EXPECT_DOUBLE_EQ(page.width_px(), 1050.0);  // 3.5 in at 300 dpi
  EXPECT_GT(figure_page(spec, PageShape::wide).width, page.width);
  // Lines and marks thinner and smaller than the screen's, in pt, but never hairlines.
  EXPECT_LT(paper.marks.path, figure_style(StyleName::screen).marks.path);
  EXPECT_GE(paper.marks.path, 0.75);
  EXPECT_GE(paper.marks.end, 4.0);
  EXPECT_LT(spacing_for(paper.typography).legend_symbol_width, Spacing{}.legend_symbol_width);
}

// A 2 x 2 grid on one 3.5 in column would set its panel headings at 4 pt: in print a panel grid
// or a 3D view beside its colour bar and legend spans both columns; on screen it keeps 8 in.
TEST(FigureStyles, PanelGridsSpanTwoColumnsInPrint) {
  const FigureSpec paper{.style = StyleName::paper};
  EXPECT_DOUBLE_EQ(figure_page(paper, PageShape::spread).width, 7.0 * 72);
  const FigureSpec four_by_three{.style = StyleName::paper, .size = {{Length{1200}, Length{900}}}};
  EXPECT_DOUBLE_EQ(figure_page(four_by_three, PageShape::spread).width, 7.0 * 72);
  EXPECT_DOUBLE_EQ(figure_page(four_by_three, PageShape::spread).height, 7.0 * 72 * 0.75);
  EXPECT_EQ(figure_page(FigureSpec{}, PageShape::spread).width,
            figure_page(FigureSpec{}, PageShape::square).width);
}

TEST(FigureStyles, SlidesAreSixteenByNine) {
  const FigureSpec spec{.style = StyleName::slides, .size = {{Length{800}, Length{800}}}};
  const FigurePage page = figure_page(spec, PageShape::square);
  EXPECT_DOUBLE_EQ(page.width / page.height, 16.0 / 9.0);
  EXPECT_DOUBLE_EQ(page.width_px(), 1920.0);
  EXPECT_DOUBLE_EQ(page.height_px(), 1080.0);
  EXPECT_GT(figure_style(StyleName::slides).typography.title, 18.0);
}

TEST(FigurePage, PixelsAreInchesTimesDpiForEveryUnit) {
  for (const double dpi : {72.0, 100.0, 300.0, 600.0}) {
    for (const auto& [width, height, inches_wide, inches_high] :
         {std::tuple{Length{3.5, LengthUnit::in}, Length{3.0, LengthUnit::in}, 3.5, 3.0},
          std::tuple{Length{89, LengthUnit::mm}, Length{80, LengthUnit::mm}, 89 / 25.4, 80 / 25.4},
          std::tuple{Length{252, LengthUnit::pt}, Length{216, LengthUnit::pt}, 3.5, 3.0},
          std::tuple{Length{700, LengthUnit::px}, Length{600, LengthUnit::px}, 700 / dpi,
                     600 / dpi}}) {
      for (const FigureStyle& style : kFigureStyles) {
        if (width.unit == LengthUnit::px && style.pixel_size != PixelSize::literal) continue;
        const FigureSpec spec{.style = style.name, .size = {{width, height}}, .dpi = dpi};
        const FigurePage page = figure_page(spec, PageShape::square);
        EXPECT_NEAR(page.width_px(), inches_wide * dpi, 1e-9) << style.key << " at " << dpi;
        EXPECT_NEAR(page.height_px(), inches_high * dpi, 1e-9) << style.key << " at " << dpi;
        EXPECT_NEAR(inches(width, dpi), inches_wide, 1e-12);
      }
    }
  }
}

TEST(FigurePage, PaperReadsAPixelSizeAsAShape) {
  const FigureSpec square{.style = StyleName::paper, .size = {{Length{1200}, Length{900}}}};
  const FigurePage page = figure_page(square, PageShape::square);
  EXPECT_DOUBLE_EQ(page.width, 3.5 * 72);
  EXPECT_DOUBLE_EQ(page.width / page.height, 1200.0 / 900.0);
  const FigureSpec wide{.style = StyleName::paper, .size = {{Length{1500}, Length{620}}}};
  EXPECT_DOUBLE_EQ(figure_page(wide, PageShape::square).width, 7.0 * 72);
  // A tall shape is kept within the page's height.
  const FigureSpec tall{.style = StyleName::paper, .size = {{Length{200}, Length{10000}}}};
  const FigurePage narrow = figure_page(tall, PageShape::square);
  EXPECT_LE(narrow.height, 7.0 * 72 + 1e-9);
  EXPECT_DOUBLE_EQ(narrow.width / narrow.height, 200.0 / 10000.0);
}

}  // namespace
}  // namespace apfield
