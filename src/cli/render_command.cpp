#include "render_command.h"

#include <iostream>
#include <memory>

#include "command.h"
#include "exit_codes.h"
#include "long_run.h"

#include "apfield/io/atomic_file.h"
#include "apfield/report/render_scenario.h"

namespace apfield::cli {

int run_render(const RenderOptions& options) {
  std::optional<std::vector<ImageFormat>> formats;
  if (!options.formats.empty()) {
    auto parsed = parse_formats(options.formats);
    if (!parsed) return fail(parsed.error());
    formats = std::move(parsed).value();
  }
  if (const auto error = check_out_folder(options.out_dir, "--out")) return fail(*error);
  const auto rendered = render_scenario_file(
      options.scenario, options.out_dir,
      {.formats = formats, .style = chosen_style(options.style), .run_json = false});
  if (!rendered) return fail(rendered.error());
  for (const FileContent& file : rendered.value().outputs) {
    std::cout << file.path.string() << " (" << file.content.size() << " bytes)\n";
  }
  return kExitOk;
}

void add_render_command(CLI::App& app) {
  auto options = std::make_shared<RenderOptions>();
  CLI::App* command =
      app.add_subcommand("render", "Draw a scenario file's figure into DIR/STEM.EXT.");
  command->add_option("SCENARIO", options->scenario, "scenario file (YAML)")
      ->required()
      ->option_text("FILE");
  command->add_option("--out", options->out_dir, "output directory (default: .)")
      ->option_text("DIR");
  command
      ->add_option("--format", options->formats,
                   "formats to write, e.g. png,svg,pdf (default: the figure section's)")
      ->delimiter(',')
      ->option_text("LIST");
  add_style_option(*command, options->style);
  command->footer(kExitCodesHelp);
  on_run(*command, [options] { return run_render(*options); });
}

}  // namespace apfield::cli
