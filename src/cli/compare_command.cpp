#include "compare_command.h"

#include <filesystem>
#include <iostream>

#include "exit_codes.h"
#include <nlohmann/json.hpp>

namespace apfield::cli {

int run_compare(const CompareOptions& options) {
  const std::string name =
      options.name.empty() ? std::filesystem::path(options.actual).stem().string() : options.name;
  const auto compared = compare_png_files(
      options.expected, options.actual, options.tolerance,
      options.diff.empty() ? std::nullopt : std::optional<std::filesystem::path>(options.diff));
  if (!compared) {
    const CompareError& error = compared.error();
    if (options.json) {
      const nlohmann::ordered_json json{
          {"name", name},
          {"verdict", error.kind == CompareError::Kind::unreadable ? "error" : "fail"},
          {"error", error.message}};
      std::cout << json.dump(2) << '\n';
    } else {
      std::cout << name << ": "
                << (error.kind == CompareError::Kind::unreadable ? "ERROR " : "FAIL ")
                << error.message << '\n';
    }
    std::cerr << "apfield: " << error.message << '\n';
    return error.kind == CompareError::Kind::unreadable ? kExitBadInput : kExitRuntimeFailure;
  }
  std::cout << (options.json ? comparison_json(name, compared.value(), options.tolerance)
                             : comparison_line(name, compared.value(), options.tolerance) + "\n");
  return compared.value().passed ? kExitOk : kExitRuntimeFailure;
}

}  // namespace apfield::cli
