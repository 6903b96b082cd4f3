#include <array>

#include "surface_figure.h"
#include <sha2.h>

#include "apfield/atomic_file.h"
#include "apfield/figure_spec.h"
#include "apfield/input_error.h"
#include "apfield/render2d.h"
#include "apfield/report.h"
#include "apfield/run_output.h"
#include "apfield/scenario_file.h"

namespace apfield {

std::string sha256_hex(const std::string& bytes) {
  SHA2_CTX context;
  SHA256Init(&context);
  SHA256Update(&context, reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
  std::array<char, SHA256_DIGEST_STRING_LENGTH> hex{};
  SHA256End(&context, hex.data());
  return hex.data();
}

Result<RenderedScenario, RenderFailure> render_scenario(
    const std::filesystem::path& scenario_file, const std::filesystem::path& out_dir,
    const std::optional<std::vector<ImageFormat>>& formats) {
  const auto loaded = load_scenario_document(scenario_file);
  if (!loaded) return RenderFailure{true, to_string(loaded.error())};
  const ScenarioDocument& document = loaded.value();

  RenderedScenario rendered;
  rendered.stem = scenario_file.stem().string();
  rendered.scenario_file = scenario_file;
  rendered.scenario_sha256 = sha256_hex(document.text);
  rendered.caption = document.figure.caption;
  rendered.varied_key = document.varied_key;

  std::vector<SimulationResult> results;
  results.reserve(document.runs.size());
  for (const ScenarioRun& run : document.runs) results.push_back(simulate(run.scenario.simulation));
  std::vector<FigureRun> figure_runs;
  for (std::size_t i = 0; i < document.runs.size(); ++i) {
    figure_runs.push_back({document.runs[i].label, &document.runs[i].scenario, &results[i]});
    rendered.runs.push_back(
        {document.runs[i].label, results[i].outcome,
         results[i].outcome_step * document.runs[i].scenario.simulation.settings.dt,
         results[i].metrics,
         run_json(document.runs[i].scenario, scenario_file.string(), results[i])});
  }
  if (document.figure.kind == FigureKind::surface) {
    auto surface = detail::build_surface_figure(document.figure, figure_runs);
    if (!surface) return RenderFailure{false, scenario_file.string() + ": " + surface.error()};
    rendered.figure = std::move(surface).value();
  } else {
    rendered.figure = build_figure(document.figure, figure_runs);
  }
  rendered.parameters = common_parameter_line(figure_runs);
  rendered.title = rendered.figure.title;
  rendered.dpi = document.figure.dpi;

  for (ImageFormat format : formats.value_or(document.figure.formats)) {
    auto bytes = render_figure(rendered.figure, format, document.figure.dpi);
    if (!bytes) return RenderFailure{false, scenario_file.string() + ": " + bytes.error().message};
    const std::filesystem::path path =
        out_dir / (rendered.stem + "." + std::string(to_string(format)));
    rendered.outputs.push_back({path, std::move(bytes).value()});
  }
  return rendered;
}

Result<RenderedScenario, RenderFailure> render_scenario_file(
    const std::filesystem::path& scenario_file, const std::filesystem::path& out_dir,
    const std::optional<std::vector<ImageFormat>>& formats) {
  auto rendered = render_scenario(scenario_file, out_dir, formats);
  if (!rendered) return rendered;
  if (const auto error = write_files_atomically(rendered.value().outputs)) {
    return RenderFailure{false, *error};
  }
  return rendered;
}

}  // namespace apfield
