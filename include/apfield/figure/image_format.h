#pragma once

#include <optional>
#include <string_view>

namespace apfield {

/// The file formats figures are written in.
enum class ImageFormat { png, svg, pdf };

/// "png", "svg" or "pdf": the format's name and file extension.
std::string_view to_string(ImageFormat format);

/// The format named `name`, or empty.
std::optional<ImageFormat> image_format_from_string(std::string_view name);

}  // namespace apfield
