#include "apfield/figure/figure_style.h"

#include <algorithm>

namespace apfield {

std::optional<StyleName> style_named(std::string_view key) {
  const auto found = std::find_if(kFigureStyles.begin(), kFigureStyles.end(),
                                  [key](const FigureStyle& style) { return style.key == key; });
  if (found == kFigureStyles.end()) return std::nullopt;
  return found->name;
}

std::string style_keys() {
  std::string keys;
  for (const FigureStyle& style : kFigureStyles)
    keys += (keys.empty() ? "" : ", ") + std::string(style.key);
  return keys;
}

}  // namespace apfield
