#include "apfield/io/input_error.h"

namespace apfield {

std::string to_string(const InputError& error) {
  std::string text = error.file;
  if (error.line > 0) {
    text.append(":").append(std::to_string(error.line));
    if (error.column > 0) text.append(":").append(std::to_string(error.column));
  }
  return text + ": " + error.message;
}

}  // namespace apfield
