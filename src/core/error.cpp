#include "apfield/core/error.h"

namespace apfield {

Error input_error(FileLocation location, std::string message) {
  return {ErrorKind::bad_input, std::move(message), std::move(location)};
}

std::string to_string(const Error& error) {
  if (!error.location) return error.message;
  const FileLocation& location = *error.location;
  std::string text = location.file;
  if (location.line > 0) {
    text.append(":").append(std::to_string(location.line));
    if (location.column > 0) text.append(":").append(std::to_string(location.column));
  }
  return text + ": " + error.message;
}

}  // namespace apfield
