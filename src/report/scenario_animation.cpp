#include "apfield/report/scenario_animation.h"

#include <cmath>

#include "apfield/core/overloaded.h"
#include "apfield/io/scenario_file.h"

namespace apfield {
namespace {

/// The runs a scenario file animates, or what stops it from being animated.
Result<std::vector<ScenarioRun>, std::string> animated_runs(const ScenarioDocument& document) {
  auto runs = std::visit(
      overloaded{
          [&](const SingleRun&) -> Result<std::vector<ScenarioRun>, std::string> {
            return std::vector<ScenarioRun>{{"", document.scenario}};
          },
          [](const VariedRuns& varied) -> Result<std::vector<ScenarioRun>, std::string> {
            return varied.runs;
          },
          [](const SweepPlan&) -> Result<std::vector<ScenarioRun>, std::string> {
            return std::string(
                "a sweep has no single run to animate (animate the scenario without its sweep: "
                "section)");
          },
          [](const BasinSpec&) -> Result<std::vector<ScenarioRun>, std::string> {
            return std::string("a basin map has no single run to animate");
          }},
      document.study);
  if (!runs) return runs;
  if (document.figure.kind == FigureKind::surface) {
    return std::string("a surface figure is not animated (animate the map of the same scenario)");
  }
  if (!animates(document.figure)) {
    return std::string(
        "its figure does not show the path (add `path` to figure.show to animate it)");
  }
  return runs;
}

}  // namespace

Result<std::vector<FileContent>, Error> animation_files(const FigureSpec& spec,
                                                        const std::vector<FigureRun>& runs,
                                                        const std::filesystem::path& out_dir,
                                                        const std::string& stem,
                                                        const AnimationOptions& options,
                                                        const FrameProgress& progress) {
  FigureSpec shaped = spec;
  const FigurePage page = figure_page(spec, PageShape::square);
  const double width = options.width ? *options.width : page.width_px();
  // The page keeps its width in pt, so text and lines keep their size relative to the figure;
  // only the resolution changes, and with a height, the page's shape.
  const double dpi = page.dpi * width / page.width_px();
  if (options.height) {
    const double height_px = std::round(page.width_px() * *options.height / width);
    shaped.size = {Length{page.width, LengthUnit::pt},
                   Length{height_px * 72.0 / page.dpi, LengthUnit::pt}};
  }
  auto animation = build_animation(shaped, runs, options.timing);
  if (!animation) return animation.error();
  std::vector<FileContent> files;
  for (std::size_t f = 0; f < options.formats.size(); ++f) {
    const AnimationFormat format = options.formats[f];
    const std::size_t formats = options.formats.size();
    const FrameProgress overall = [&progress, f, formats](std::size_t done, std::size_t total) {
      return !progress || progress(f * total + done, formats * total);
    };
    auto bytes = render_animation(animation.value(), format, dpi, overall);
    if (!bytes) return bytes.error();
    files.push_back(
        {out_dir / (stem + "." + std::string(to_string(format))), std::move(bytes).value()});
  }
  return files;
}

Result<std::vector<FileContent>, Error> animate_scenario(const std::filesystem::path& scenario_file,
                                                         const std::filesystem::path& out_dir,
                                                         const AnimationOptions& options,
                                                         const FrameProgress& progress) {
  const auto loaded = load_scenario_document(scenario_file);
  if (!loaded) return loaded.error();
  const ScenarioDocument& document = loaded.value();
  const auto animated = animated_runs(document);
  if (!animated) {
    return input_error({scenario_file.string()}, "cannot animate: " + animated.error());
  }
  std::vector<SimulationResult> results;
  results.reserve(animated.value().size());
  std::vector<FigureRun> runs;
  for (const ScenarioRun& run : animated.value()) {
    results.push_back(simulate(run.scenario.simulation));
    runs.push_back({run.label, &run.scenario, &results.back()});
  }
  auto files = animation_files(document.figure, runs, out_dir, scenario_file.stem().string(),
                               options, progress);
  if (!files) {
    return Error{files.error().kind, scenario_file.string() + ": " + files.error().message};
  }
  return files;
}

}  // namespace apfield
