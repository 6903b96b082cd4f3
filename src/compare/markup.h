#pragma once

#include <string>
#include <string_view>

namespace apfield::detail {

/// `text` with every byte sequence that is not UTF-8, and every control character but tab and
/// newline, replaced by U+FFFD: file names are bytes, and HTML, XML and JSON want text.
std::string valid_text(std::string_view text);

/// valid_text(text) escaped for HTML and XML, in element content and in quoted attributes alike.
std::string escape_markup(std::string_view text);

/// A relative path as a URL path: each byte outside the unreserved characters and '/' as %XX.
std::string url_path(std::string_view relative);

}  // namespace apfield::detail
