// Loads a scenario file, simulates it and draws its figure as PNG, through the installed apfield:
//   embed SCENARIO.yaml OUT_DIR  ->  OUT_DIR/STEM.png, and how each run ended, on stdout
#include <iostream>

#include "apfield/report/render_scenario.h"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: embed SCENARIO.yaml OUT_DIR\n";
    return 2;
  }
  const auto drawn =
      apfield::render_scenario_file(argv[1], argv[2], {.formats = {{apfield::ImageFormat::png}}});
  if (!drawn) {
    std::cerr << apfield::to_string(drawn.error()) << '\n';
    return 2;
  }
  for (const auto& run : drawn.value().runs) std::cout << apfield::to_string(run.outcome) << '\n';
}
