#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "apfield/core/error.h"
#include "apfield/core/result.h"

namespace apfield {

/// A file to be written, whole.
struct FileContent {
  std::filesystem::path path;
  std::string content;
};

/// A file written in pieces, for outputs too large to hold in memory (a 2000 x 2000 basin CSV is
/// 650 MB): the bytes go to a temporary file beside the target (TARGET.tmp-XXXXXX) until
/// write_files_atomically renames it into place with the other files; dropped uncommitted, it
/// removes its temporary file.
class StagedFile {
 public:
  /// Creates the temporary file; the runtime_failure naming the target when it cannot.
  static Result<StagedFile, Error> create(const std::filesystem::path& target);

  StagedFile(StagedFile&& other) noexcept;
  StagedFile& operator=(StagedFile&& other) noexcept;
  StagedFile(const StagedFile&) = delete;
  StagedFile& operator=(const StagedFile&) = delete;
  ~StagedFile();

  /// Writes `bytes` after what was appended so far; the runtime_failure naming the target.
  std::optional<Error> append(std::string_view bytes);

  /// Writes `bytes` at `offset`, from any thread (parts of a file filled in parallel); the
  /// runtime_failure naming the target.
  std::optional<Error> write_at(std::uint64_t offset, std::string_view bytes) const;

  /// Where the file goes once committed.
  const std::filesystem::path& target() const { return target_; }

  /// Where its bytes are until then.
  const std::filesystem::path& staged_path() const { return staged_; }

  /// Closes the file and renames it onto its target; the runtime_failure naming the target.
  std::optional<Error> commit();

 private:
  StagedFile(std::filesystem::path target, std::filesystem::path staged, int descriptor);
  Error failure(const std::string& what) const;
  void discard();

  std::filesystem::path target_;
  std::filesystem::path staged_;
  int descriptor_ = -1;
  std::uint64_t appended_ = 0;
};

/// Writes every file or none: each goes to a temporary file beside its target first (`staged`
/// ones are there already), and only when all were written completely are they renamed into
/// place, so a reader never sees a partial file and a failed write (a missing folder, a full disk)
/// creates or changes no target and leaves no temporary file behind. Returns the runtime_failure,
/// naming the file, if any.
std::optional<Error> write_files_atomically(const std::vector<FileContent>& files,
                                            std::vector<StagedFile> staged = {});

/// Checks, before a command's work starts, that `folder` can take its outputs: an existing folder,
/// or a path not there yet, which create_folder makes when the outputs are written (so a run that
/// fails leaves no empty folder). Returns the runtime_failure, naming `option`, when it is a file.
std::optional<Error> check_out_folder(const std::filesystem::path& folder, std::string_view option);

/// Creates `folder` and whichever of its parents are missing, as `mkdir -p` does; the
/// runtime_failure naming it when it cannot.
std::optional<Error> create_folder(const std::filesystem::path& folder);

}  // namespace apfield
