#include "apfield/figure/image_format.h"

#include <array>
#include <utility>

namespace apfield {
namespace {

constexpr std::array<std::pair<ImageFormat, std::string_view>, 3> kFormatNames{{
    {ImageFormat::png, "png"},
    {ImageFormat::svg, "svg"},
    {ImageFormat::pdf, "pdf"},
}};

}  // namespace

std::string_view to_string(ImageFormat format) {
  for (const auto& [value, name] : kFormatNames) {
    if (value == format) return name;
  }
  return "png";
}

std::optional<ImageFormat> image_format_from_string(std::string_view name) {
  for (const auto& [value, candidate] : kFormatNames) {
    if (candidate == name) return value;
  }
  return std::nullopt;
}

}  // namespace apfield
