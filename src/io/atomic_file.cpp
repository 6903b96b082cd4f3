#include "apfield/io/atomic_file.h"

#include <cerrno>
#include <cstdio>
#include <cstring>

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

/// A temporary file beside its target, removed unless it was renamed into place.
class TemporaryFile {
 public:
  explicit TemporaryFile(const std::filesystem::path& target) : target_(target) {}
  TemporaryFile(const TemporaryFile&) = delete;
  TemporaryFile& operator=(const TemporaryFile&) = delete;
  TemporaryFile(TemporaryFile&& other) noexcept
      : target_(std::move(other.target_)), path_(std::move(other.path_)) {
    other.path_.clear();
  }
  ~TemporaryFile() {
    if (!path_.empty()) ::unlink(path_.c_str());
  }

  /// Creates the file and writes `content` into it; returns the error, if any.
  std::optional<Error> write(const std::string& content) {
    std::string pattern = target_.string() + ".tmp-XXXXXX";
    const int fd = ::mkstemp(pattern.data());
    if (fd < 0) return failure("cannot create a file in its folder");
    path_ = pattern;
    ::fchmod(fd, default_file_mode());
    std::size_t written = 0;
    while (written < content.size()) {
      const ssize_t n = ::write(fd, content.data() + written, content.size() - written);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) {
        const auto error = failure("write failed");
        ::close(fd);
        return error;
      }
      written += static_cast<std::size_t>(n);
    }
    if (::close(fd) != 0) return failure("write failed");
    return std::nullopt;
  }

  /// Moves the written file onto its target.
  std::optional<Error> commit() {
    if (std::rename(path_.c_str(), target_.c_str()) != 0)
      return failure("cannot rename into place");
    path_.clear();
    return std::nullopt;
  }

 private:
  Error failure(const std::string& what) const {
    return {ErrorKind::runtime_failure,
            target_.string() + ": " + what + ": " + std::strerror(errno)};
  }

  std::filesystem::path target_;
  std::string path_;
};

}  // namespace

std::optional<Error> write_files_atomically(const std::vector<FileContent>& files) {
  std::vector<TemporaryFile> temporaries;
  temporaries.reserve(files.size());
  for (const FileContent& file : files) {
    temporaries.emplace_back(file.path);
    if (auto error = temporaries.back().write(file.content)) return error;
  }
  for (TemporaryFile& temporary : temporaries) {
    if (auto error = temporary.commit()) return error;
  }
  return std::nullopt;
}

}  // namespace apfield
