#pragma once

namespace apfield::cli {

/// The command line's exit codes, as `apfield --help` documents them.
inline constexpr int kExitOk = 0;
inline constexpr int kExitRuntimeFailure = 1;  ///< e.g. an output file could not be written
inline constexpr int kExitBadInput = 2;        ///< a bad scenario file or command line

}  // namespace apfield::cli
