#include "apfield/report/render_scenario.h"

#include <array>
#include <variant>

#include <sha2.h>

#include "apfield/core/number_format.h"
#include "apfield/io/atomic_file.h"
#include "apfield/io/scenario_file.h"
#include "apfield/report/study.h"

namespace apfield {

namespace {

void add_bytes(SHA2_CTX& context, const void* bytes, std::size_t size) {
  SHA256Update(&context, static_cast<const std::uint8_t*>(bytes), size);
}

std::string hex_digest(SHA2_CTX& context) {
  std::array<char, SHA256_DIGEST_STRING_LENGTH> hex{};
  SHA256End(&context, hex.data());
  return hex.data();
}

}  // namespace

std::string sha256_hex(const std::string& bytes) {
  SHA2_CTX context;
  SHA256Init(&context);
  add_bytes(context, bytes.data(), bytes.size());
  return hex_digest(context);
}

std::string scenario_sha256(const ScenarioDocument& document) {
  SHA2_CTX context;
  SHA256Init(&context);
  add_bytes(context, document.text.data(), document.text.size());
  for (const auto& map : document.maps) {
    const OccupancyGrid& grid = map->grid;
    // The header line keeps two maps whose cells happen to line up from hashing alike.
    const std::string header =
        "\nmap " + std::to_string(grid.width) + " " + std::to_string(grid.height) + " " +
        shortest(grid.resolution) + " " + shortest(grid.origin.x()) + " " +
        shortest(grid.origin.y()) +
        (map->unknown == UnknownCells::free ? " unknown free\n" : " unknown occupied\n");
    add_bytes(context, header.data(), header.size());
    add_bytes(context, grid.cells.data(), grid.cells.size() * sizeof(Cell));
  }
  return hex_digest(context);
}

Result<RenderedScenario, Error> render_scenario(const std::filesystem::path& scenario_file,
                                                const std::filesystem::path& out_dir,
                                                const RenderOverrides& overrides) {
  auto loaded = load_scenario_document(scenario_file);
  if (!loaded) return loaded.error();
  return render_scenario(std::move(loaded).value(), scenario_file, out_dir, overrides);
}

Result<RenderedScenario, Error> render_scenario(ScenarioDocument document,
                                                const std::filesystem::path& scenario_file,
                                                const std::filesystem::path& out_dir,
                                                const RenderOverrides& overrides) {
  if (overrides.style) document.figure.style = *overrides.style;
  const std::string stem = scenario_file.stem().string();
  // The figure set keeps a sweep's CSV beside its figure; a basin map's would hold a row per cell.
  const bool sweep = std::holds_alternative<SweepPlan>(document.study);
  auto study =
      run_study(document, {.scenario_file = scenario_file,
                           .out_dir = out_dir,
                           .formats = overrides.formats,
                           .table = sweep ? std::optional(out_dir / (stem + ".csv")) : std::nullopt,
                           .animate = overrides.animate,
                           .run_json = overrides.run_json,
                           .stop = overrides.stop,
                           .progress = overrides.progress});
  if (!study) {
    Error error = study.error();
    if (!error.location) error.location = FileLocation{scenario_file.string()};
    return error;
  }
  if (!study.value()) return Error{ErrorKind::interrupted, stem + ": interrupted"};
  StudyOutput output = *std::move(study).value();
  RenderedScenario rendered{.stem = stem,
                            .scenario_file = scenario_file,
                            .scenario_sha256 = scenario_sha256(document),
                            .title = output.figure.title,
                            .caption = document.figure.caption,
                            .parameters = std::move(output.parameters),
                            .varied_key = std::move(output.varied_key),
                            .runs = std::move(output.runs),
                            .notes = std::move(output.notes),
                            .outputs = {},
                            .figure = std::move(output.figure),
                            .dpi = document.figure.raster_dpi()};
  if (output.table) rendered.outputs.push_back(std::move(*output.table));
  for (FileContent& file : output.figures) rendered.outputs.push_back(std::move(file));
  return rendered;
}

Result<RenderedScenario, Error> render_scenario_file(const std::filesystem::path& scenario_file,
                                                     const std::filesystem::path& out_dir,
                                                     const RenderOverrides& overrides) {
  auto rendered = render_scenario(scenario_file, out_dir, overrides);
  if (!rendered) return rendered;
  if (auto error = create_folder(out_dir)) return *error;
  if (auto error = write_files_atomically(rendered.value().outputs)) return *error;
  return rendered;
}

}  // namespace apfield
