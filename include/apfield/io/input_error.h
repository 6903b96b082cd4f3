#pragma once

#include <string>

namespace apfield {

/// Something wrong with a file apfield was given, and where: what a user needs to fix it.
struct InputError {
  std::string file;     ///< the file as the user named it
  int line = 0;         ///< 1-based; 0 when the problem is the file as a whole
  int column = 0;       ///< 1-based; 0 when unknown
  std::string message;  ///< what is wrong and what is allowed
};

/// "FILE:LINE:COLUMN: MESSAGE" (line and column left out when unknown), as compilers print it.
std::string to_string(const InputError& error);

}  // namespace apfield
