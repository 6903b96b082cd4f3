#include "apfield/compare/folder_report.h"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <system_error>
#include <vector>

#include "compare_images.h"
#include "file_copy.h"
#include "markup.h"
#include <fcntl.h>
#include <sys/stat.h>

#include "apfield/compare/folder_summary.h"
#include "apfield/core/number_format.h"
#include "apfield/core/parallel.h"

namespace apfield {
namespace {

namespace fs = std::filesystem;

/// Which of a failing image's three files the report holds.
struct ShownImages {
  bool expected = false;
  bool actual = false;
  bool diff = false;
};

Error write_error(const std::string& what) { return {ErrorKind::runtime_failure, what}; }

/// Copies a failing image's files into the staged report and draws its difference.
Result<ShownImages, Error> stage_images(const FolderComparison& folders, const ImageResult& image,
                                        const fs::path& staged) {
  const fs::path expected = folders.baseline / image.relative;
  const fs::path actual = folders.results / image.relative;
  const fs::path into = staged / "images" / image.relative;
  std::error_code status;
  ShownImages shown{.expected = fs::is_regular_file(expected, status),
                    .actual = fs::is_regular_file(actual, status),
                    .diff = image.comparison.has_value()};
  if (shown.expected) {
    if (auto error = detail::copy_file_atomically(expected, into / "expected.png")) {
      return write_error(*error);
    }
  }
  if (shown.actual) {
    if (auto error = detail::copy_file_atomically(actual, into / "actual.png")) {
      return write_error(*error);
    }
  }
  if (shown.diff) {
    const auto drawn = detail::compare_files(expected, actual, folders.tolerance, into / "diff.png",
                                             detail::DiffPanels::difference);
    if (!drawn) return write_error(drawn.error().message);
  }
  return shown;
}

std::string measurements_cells(const ImageResult& image) {
  if (!image.comparison) return "<td></td><td></td>";
  const Comparison& comparison = *image.comparison;
  return "<td>" + readable(comparison.rms) + "</td><td>" + std::to_string(comparison.diff_pixels) +
         " (" + readable(100.0 * comparison.diff_ratio) + " %)</td>";
}

std::string image_cell(const fs::path& relative, const char* file, bool shown) {
  if (!shown) return "<td class=\"none\">none</td>";
  const std::string href =
      detail::escape_markup(detail::url_path(("images" / relative / file).generic_string()));
  return "<td><a href=\"" + href + "\"><img src=\"" + href + "\" alt=\"" + file + "\"></a></td>";
}

void write_failure(std::ostringstream& html, const ImageResult& image, const ShownImages& shown) {
  html << "<section>\n<h3>" << detail::escape_markup(image.relative.generic_string())
       << " <span class=\"verdict\">" << verdict_name(image.verdict) << "</span></h3>\n<p>"
       << detail::escape_markup(image.reason) << "</p>\n"
       << "<table><tr><th>expected</th><th>actual</th><th>diff</th></tr>\n<tr>"
       << image_cell(image.relative, "expected.png", shown.expected)
       << image_cell(image.relative, "actual.png", shown.actual)
       << image_cell(image.relative, "diff.png", shown.diff) << "</tr></table>\n</section>\n";
}

constexpr const char* kStyle =
    "body{font-family:sans-serif;margin:1.5em;color:#222}"
    "h3 .verdict{background:#c62828;color:#fff;border-radius:3px;padding:0 .4em;font-size:.8em}"
    "table{border-collapse:collapse}td,th{border:1px solid #ccc;padding:.3em .6em;"
    "vertical-align:top;text-align:left}img{max-width:30vw}"
    "td.none{color:#888}section{margin-bottom:2em}";

std::string report_html(const FolderComparison& folders, const std::vector<ShownImages>& shown) {
  const FolderTotals totals = folders.totals();
  std::ostringstream html;
  html << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
       << "<title>apfield compare: " << (folders.passed() ? "passed" : "failed") << "</title>\n"
       << "<style>" << kStyle << "</style>\n</head>\n<body>\n<h1>apfield compare: "
       << (folders.passed() ? "passed" : "failed") << "</h1>\n<p>" << totals_line(totals)
       << ".<br>Baseline <code>" << detail::escape_markup(folders.baseline.string())
       << "</code>, results <code>" << detail::escape_markup(folders.results.string())
       << "</code>; tolerance " << detail::escape_markup(tolerance_text(folders.tolerance))
       << ".</p>\n";
  if (totals.failed() > 0) html << "<h2>Failures (" << totals.failed() << ")</h2>\n";
  for (std::size_t i = 0; i < folders.images.size(); ++i) {
    if (folders.images[i].verdict != ImageVerdict::pass) {
      write_failure(html, folders.images[i], shown[i]);
    }
  }
  html << "<details>\n<summary>" << totals.passed << " passed</summary>\n"
       << "<table><tr><th>image</th><th>rms</th><th>differing px</th></tr>\n";
  for (const ImageResult& image : folders.images) {
    if (image.verdict != ImageVerdict::pass) continue;
    html << "<tr><td>" << detail::escape_markup(image.relative.generic_string()) << "</td>"
         << measurements_cells(image) << "</tr>\n";
  }
  html << "</table>\n</details>\n</body>\n</html>\n";
  return html.str();
}

/// A new folder beside `folder`, removed with whatever it holds when the guard goes.
class StagingFolder {
 public:
  static Result<StagingFolder, Error> create(const fs::path& folder) {
    std::string pattern = folder.string() + ".tmp-XXXXXX";
    if (::mkdtemp(pattern.data()) == nullptr) {
      return write_error(folder.string() +
                         ": cannot create a folder beside it: " + std::strerror(errno));
    }
    // mkdtemp's 0700 would hide the report from a CI's web server.
    const mode_t mask = ::umask(0);
    ::umask(mask);
    ::chmod(pattern.c_str(), 0777 & ~mask);
    return StagingFolder(pattern);
  }
  StagingFolder(StagingFolder&& other) noexcept : path_(std::move(other.path_)) {
    other.path_.clear();
  }
  StagingFolder(const StagingFolder&) = delete;
  StagingFolder& operator=(const StagingFolder&) = delete;
  StagingFolder& operator=(StagingFolder&&) = delete;
  ~StagingFolder() {
    std::error_code status;
    if (!path_.empty()) fs::remove_all(path_, status);
  }
  const fs::path& path() const { return path_; }

 private:
  explicit StagingFolder(fs::path folder) : path_(std::move(folder)) {}
  fs::path path_;
};

/// Puts the staged report in `folder`'s place. An earlier report is swapped with it at once
/// (the staged path then holds the old one, which its guard removes); where the file system
/// cannot swap, the old report is moved aside first.
std::optional<Error> move_into_place(const fs::path& staged, const fs::path& folder) {
  std::error_code status;
  if (!fs::exists(folder, status)) {
    if (std::rename(staged.c_str(), folder.c_str()) == 0) return std::nullopt;
  } else if (::renameat2(AT_FDCWD, staged.c_str(), AT_FDCWD, folder.c_str(), RENAME_EXCHANGE) ==
             0) {
    return std::nullopt;
  } else if (errno == EINVAL || errno == ENOSYS) {
    auto aside = StagingFolder::create(folder);
    if (!aside) return aside.error();
    if (std::rename(folder.c_str(), aside.value().path().c_str()) == 0) {
      if (std::rename(staged.c_str(), folder.c_str()) == 0) return std::nullopt;
      const int failure = errno;
      std::rename(aside.value().path().c_str(), folder.c_str());
      errno = failure;
    }
  }
  return write_error(folder.string() +
                     ": cannot move the report into place: " + std::strerror(errno));
}

}  // namespace

std::optional<Error> check_report_folder(const fs::path& folder) {
  std::error_code status;
  if (!fs::exists(folder, status)) return std::nullopt;
  const bool earlier_report = fs::is_regular_file(folder / "summary.json", status);
  if (fs::is_directory(folder, status) && (earlier_report || fs::is_empty(folder, status))) {
    return std::nullopt;
  }
  return Error{ErrorKind::bad_input,
               folder.string() +
                   ": --report needs a new or empty folder, or an earlier report "
                   "(it holds summary.json) to replace"};
}

std::optional<Error> write_folder_report(const FolderComparison& folders,
                                         const fs::path& folder_as_given) {
  // "out/report/" names the folder "out/report": its staging folder goes beside it, not inside.
  const fs::path folder =
      folder_as_given.has_filename() ? folder_as_given : folder_as_given.parent_path();
  std::error_code status;
  const fs::path parent = folder.parent_path().empty() ? fs::path(".") : folder.parent_path();
  fs::create_directories(parent, status);
  if (status) {
    return write_error(parent.string() + ": cannot create the folder: " + status.message());
  }
  auto staging = StagingFolder::create(folder);
  if (!staging) return staging.error();
  const fs::path& staged = staging.value().path();

  std::vector<ShownImages> shown(folders.images.size());
  std::vector<std::optional<Error>> errors(folders.images.size());
  for_each_index(folders.images.size(), 0, [&](std::size_t i) {
    if (folders.images[i].verdict == ImageVerdict::pass) return;
    auto staged_images = stage_images(folders, folders.images[i], staged);
    if (staged_images) {
      shown[i] = staged_images.value();
    } else {
      errors[i] = staged_images.error();
    }
  });
  for (const auto& error : errors) {
    if (error) return error;
  }
  const std::pair<const char*, std::string> texts[] = {
      {"summary.json", folder_summary_json(folders)},
      {"summary.md", folder_summary_markdown(folders)},
      {"index.html", report_html(folders, shown)}};
  for (const auto& [name, content] : texts) {
    if (auto error = detail::write_file_atomically(staged / name, content)) {
      return write_error(*error);
    }
  }
  return move_into_place(staged, folder);
}

}  // namespace apfield
