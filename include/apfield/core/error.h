#pragma once

#include <optional>
#include <string>

namespace apfield {

/// What kind of failure an error is: what its user can do about it, and so the command line's
/// exit code.
enum class ErrorKind {
  bad_input,        ///< a file or option the user gave is wrong: fix it and run again
  runtime_failure,  ///< the input is fine, but an output could not be made or written
  interrupted,      ///< stopped on request (Ctrl-C) before it was done
};

/// A place in a file, as compilers name it.
struct FileLocation {
  std::string file;  ///< the file as the user named it
  int line = 0;      ///< 1-based; 0 when the problem is the file as a whole
  int column = 0;    ///< 1-based; 0 when unknown
};

/// Why a function at apfield's edges (reading files, drawing, writing) could not do its work.
struct Error {
  ErrorKind kind = ErrorKind::bad_input;
  std::string message;                   ///< what is wrong and what is allowed
  std::optional<FileLocation> location;  ///< where in the user's file, when it is about one
};

/// A bad_input error about the user's file at `location`.
Error input_error(FileLocation location, std::string message);

/// "FILE:LINE:COLUMN: MESSAGE" (line and column left out when unknown, the location when there is
/// none), as compilers print it.
std::string to_string(const Error& error);

}  // namespace apfield
