#include "command.h"

#include <exception>
#include <iostream>

#include "exit_codes.h"

namespace apfield::cli {

int fail(const Error& error) {
  std::cerr << "apfield: " << to_string(error) << '\n';
  return exit_code(error.kind);
}

void on_run(CLI::App& command, std::function<int()> run) {
  // App::parse returns nothing, so a failed command leaves it the way CLI11 provides: as a
  // CLI::RuntimeError carrying the exit code, which App::exit would return without printing.
  command.callback([run = std::move(run)] {
    if (const int code = run(); code != kExitOk) throw CLI::RuntimeError(code);
  });
}

void add_style_option(CLI::App& command, std::string& style) {
  command
      .add_option("--style", style,
                  "draw every figure in this style: " + style_keys() +
                      " (default: each file's figure.style)")
      ->check([](const std::string& value) {
        return style_named(value) ? std::string() : "'" + value + "' is not one of " + style_keys();
      })
      ->option_text("STYLE");
}

std::optional<StyleName> chosen_style(const std::string& style) {
  if (style.empty()) return std::nullopt;
  return style_named(style);
}

int parse_and_run(CLI::App& app, int argc, char** argv) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::RuntimeError& failed) {
    return failed.get_exit_code();
  } catch (const CLI::ParseError& error) {
    // --help and --version end the parse too, with exit code 0.
    return app.exit(error) == kExitOk ? kExitOk : exit_code(ErrorKind::bad_input);
  } catch (const std::exception& error) {
    return fail({ErrorKind::runtime_failure, error.what()});
  }
  return kExitOk;
}

}  // namespace apfield::cli
