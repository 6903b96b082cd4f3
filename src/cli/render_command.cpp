#include "render_command.h"

#include <filesystem>
#include <iostream>

#include "exit_codes.h"
#include "long_run.h"

#include "apfield/report/render_scenario.h"

namespace apfield::cli {

int run_render(const RenderOptions& options) {
  std::optional<std::vector<ImageFormat>> formats;
  if (!options.formats.empty()) {
    auto parsed = parse_formats(options.formats);
    if (!parsed) {
      std::cerr << "apfield: " << parsed.error() << '\n';
      return kExitBadInput;
    }
    formats = std::move(parsed).value();
  }
  if (!std::filesystem::is_directory(options.out_dir)) {
    std::cerr << "apfield: --out: '" << options.out_dir << "' is not a directory\n";
    return kExitRuntimeFailure;
  }
  const auto rendered = render_scenario_file(options.scenario, options.out_dir, formats);
  if (!rendered) {
    std::cerr << "apfield: " << rendered.error().message << '\n';
    return rendered.error().bad_input ? kExitBadInput : kExitRuntimeFailure;
  }
  for (const FileContent& file : rendered.value().outputs) {
    std::cout << file.path.string() << " (" << file.content.size() << " bytes)\n";
  }
  return kExitOk;
}

}  // namespace apfield::cli
