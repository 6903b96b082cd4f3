#include "file_copy.h"

#include <cerrno>
#include <cstring>
#include <functional>
#include <system_error>

#include <sys/stat.h>
#include <unistd.h>

namespace apfield::detail {
namespace {

/// Runs `fill` on a new temporary file beside `target` (its descriptor and path), then renames
/// it onto `target`; removes it on any failure.
std::optional<std::string> replace_file(
    const std::filesystem::path& target,
    const std::function<std::optional<std::string>(int, const std::filesystem::path&)>& fill) {
  std::error_code status;
  std::filesystem::create_directories(target.parent_path(), status);
  if (status)
    return target.parent_path().string() + ": cannot create the folder: " + status.message();
  std::string temporary = target.string() + ".tmp-XXXXXX";
  const int descriptor = ::mkstemp(temporary.data());
  if (descriptor < 0) {
    return target.string() + ": cannot create a file in its folder: " + std::strerror(errno);
  }
  const mode_t mask = ::umask(0);  // mkstemp's 0600 would hide the file from a CI's web server
  ::umask(mask);
  ::fchmod(descriptor, 0666 & ~mask);
  std::optional<std::string> error = fill(descriptor, temporary);
  if (::close(descriptor) != 0 && !error) error = target.string() + ": write failed";
  if (!error && std::rename(temporary.c_str(), target.c_str()) != 0) {
    error = target.string() + ": cannot rename into place: " + std::strerror(errno);
  }
  if (error) ::unlink(temporary.c_str());
  return error;
}

}  // namespace

std::optional<std::string> copy_file_atomically(const std::filesystem::path& source,
                                                const std::filesystem::path& target) {
  return replace_file(target, [&](int, const std::filesystem::path& temporary) {
    std::error_code status;
    std::filesystem::copy_file(source, temporary, std::filesystem::copy_options::overwrite_existing,
                               status);
    return status ? std::optional<std::string>(target.string() + ": cannot copy " +
                                               source.string() + ": " + status.message())
                  : std::nullopt;
  });
}

std::optional<std::string> write_file_atomically(const std::filesystem::path& target,
                                                 std::string_view content) {
  return replace_file(target, [&](int descriptor, const std::filesystem::path&) {
    std::size_t written = 0;
    while (written < content.size()) {
      const ssize_t n = ::write(descriptor, content.data() + written, content.size() - written);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) return std::optional<std::string>(target.string() + ": write failed");
      written += static_cast<std::size_t>(n);
    }
    return std::optional<std::string>();
  });
}

}  // namespace apfield::detail
