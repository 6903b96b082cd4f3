#include "apfield/io/atomic_file.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <utility>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace apfield {
namespace {

/// The permissions a plainly created file gets (0666 less the umask); mkstemp's are 0600.
mode_t default_file_mode() {
  const mode_t mask = ::umask(0);
  ::umask(mask);
  return 0666 & ~mask;
}

}  // namespace

Result<StagedFile, Error> StagedFile::create(const std::filesystem::path& target) {
  std::string pattern = target.string() + ".tmp-XXXXXX";
  const int descriptor = ::mkstemp(pattern.data());
  if (descriptor < 0) {
    return Error{ErrorKind::runtime_failure,
                 target.string() + ": cannot create a file in its folder: " + std::strerror(errno)};
  }
  ::fchmod(descriptor, default_file_mode());
  return StagedFile(target, pattern, descriptor);
}

StagedFile::StagedFile(std::filesystem::path target, std::filesystem::path staged, int descriptor)
    : target_(std::move(target)), staged_(std::move(staged)), descriptor_(descriptor) {}

StagedFile::StagedFile(StagedFile&& other) noexcept
    : target_(std::move(other.target_)),
      staged_(std::move(other.staged_)),
      descriptor_(std::exchange(other.descriptor_, -1)),
      appended_(other.appended_) {
  other.staged_.clear();
}

StagedFile& StagedFile::operator=(StagedFile&& other) noexcept {
  if (this == &other) return *this;
  discard();
  target_ = std::move(other.target_);
  staged_ = std::move(other.staged_);
  other.staged_.clear();
  descriptor_ = std::exchange(other.descriptor_, -1);
  appended_ = other.appended_;
  return *this;
}

StagedFile::~StagedFile() { discard(); }

void StagedFile::discard() {
  if (descriptor_ >= 0) ::close(descriptor_);
  descriptor_ = -1;
  if (!staged_.empty()) ::unlink(staged_.c_str());
  staged_.clear();
}

std::optional<Error> StagedFile::append(std::string_view bytes) {
  if (auto error = write_at(appended_, bytes)) return error;
  appended_ += bytes.size();
  return std::nullopt;
}

std::optional<Error> StagedFile::write_at(std::uint64_t offset, std::string_view bytes) const {
  std::size_t written = 0;
  while (written < bytes.size()) {
    const ssize_t n = ::pwrite(descriptor_, bytes.data() + written, bytes.size() - written,
                               static_cast<off_t>(offset + written));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return failure("write failed");
    written += static_cast<std::size_t>(n);
  }
  return std::nullopt;
}

std::optional<Error> StagedFile::commit() {
  const int descriptor = std::exchange(descriptor_, -1);
  if (::close(descriptor) != 0) return failure("write failed");
  if (std::rename(staged_.c_str(), target_.c_str()) != 0) {
    return failure("cannot rename into place");
  }
  staged_.clear();
  return std::nullopt;
}

Error StagedFile::failure(const std::string& what) const {
  return {ErrorKind::runtime_failure, target_.string() + ": " + what + ": " + std::strerror(errno)};
}

std::optional<Error> write_files_atomically(const std::vector<FileContent>& files,
                                            std::vector<StagedFile> staged) {
  std::vector<StagedFile> temporaries;
  temporaries.reserve(files.size() + staged.size());
  for (const FileContent& file : files) {
    auto temporary = StagedFile::create(file.path);
    if (!temporary) return temporary.error();
    temporaries.push_back(std::move(temporary).value());
    if (auto error = temporaries.back().append(file.content)) return error;
  }
  for (StagedFile& file : staged) temporaries.push_back(std::move(file));
  for (StagedFile& temporary : temporaries) {
    if (auto error = temporary.commit()) return error;
  }
  return std::nullopt;
}

std::optional<Error> check_out_folder(const std::filesystem::path& folder,
                                      std::string_view option) {
  std::error_code status;
  const bool exists = std::filesystem::exists(folder, status);
  if (!exists || std::filesystem::is_directory(folder, status)) return std::nullopt;
  return Error{ErrorKind::runtime_failure,
               std::string(option) + ": '" + folder.string() + "' is not a directory"};
}

std::optional<Error> create_folder(const std::filesystem::path& folder) {
  std::error_code status;
  std::filesystem::create_directories(folder, status);
  if (!status) return std::nullopt;
  return Error{ErrorKind::runtime_failure,
               folder.string() + ": cannot create: " + status.message()};
}

}  // namespace apfield
