#include "apfield/core/number_format.h"

#include <array>
#include <charconv>
#include <cstdio>
#include <cstdlib>

namespace apfield {

std::string shortest(double x) {
  std::array<char, 32> buffer{};
  const auto [end, error] = std::to_chars(buffer.data(), buffer.data() + buffer.size(), x);
  return error == std::errc{} ? std::string(buffer.data(), end) : std::string("?");
}

std::string readable(double x) {
  std::array<char, 32> text{};
  std::snprintf(text.data(), text.size(), "%g", x);
  return text.data();
}

double tidy(double x) {
  std::array<char, 32> text{};
  std::snprintf(text.data(), text.size(), "%.12g", x);
  return std::strtod(text.data(), nullptr);
}

}  // namespace apfield
