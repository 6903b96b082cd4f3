#include "apfield/compare/folder_compare.h"

#include <set>
#include <system_error>

#include "apfield/core/parallel.h"

namespace apfield {
namespace {

namespace fs = std::filesystem;

Error unreadable_folder(const fs::path& folder, const std::string& what) {
  return {ErrorKind::bad_input, folder.string() + ": " + what};
}

/// Whether `entry` is the folder the search leaves out.
bool skipped(const fs::directory_entry& entry, const std::optional<fs::path>& skip) {
  std::error_code status;
  return skip && entry.is_directory(status) && fs::equivalent(entry.path(), *skip, status);
}

/// Every *.png under `folder`, relative to it.
Result<std::set<fs::path>, Error> png_files(const fs::path& folder,
                                            const std::optional<fs::path>& skip) {
  std::error_code status;
  if (!fs::is_directory(folder, status)) {
    return unreadable_folder(folder,
                             fs::exists(folder, status) ? "not a folder" : "no such folder");
  }
  std::set<fs::path> files;
  fs::recursive_directory_iterator entry(folder, status);
  for (; !status && entry != fs::recursive_directory_iterator(); entry.increment(status)) {
    if (skipped(*entry, skip)) {
      entry.disable_recursion_pending();
    } else if (entry->path().extension() == ".png" && !entry->is_directory(status)) {
      files.insert(entry->path().lexically_relative(folder));
    }
  }
  if (status) return unreadable_folder(folder, "cannot be read: " + status.message());
  return files;
}

ImageResult compare_image(const fs::path& relative, const FolderComparison& folders) {
  ImageResult image{.relative = relative};
  const auto compared =
      compare_png_files(folders.baseline / relative, folders.results / relative, folders.tolerance);
  if (compared) {
    image.comparison = compared.value();
    image.verdict = compared.value().passed ? ImageVerdict::pass : ImageVerdict::fail;
    if (!compared.value().passed) {
      image.reason = comparison_details(compared.value(), folders.tolerance);
    }
  } else {
    // bad_input: a file that is no readable PNG; otherwise the sizes differ.
    const bool unreadable = compared.error().kind == ErrorKind::bad_input;
    image.verdict = unreadable ? ImageVerdict::error : ImageVerdict::fail;
    image.reason = compared.error().message;
  }
  return image;
}

}  // namespace

std::string_view verdict_name(ImageVerdict verdict) {
  switch (verdict) {
    case ImageVerdict::pass:
      return "pass";
    case ImageVerdict::fail:
      return "fail";
    case ImageVerdict::missing:
      return "missing";
    case ImageVerdict::new_image:
      return "new";
    case ImageVerdict::error:
      return "error";
  }
  return "error";  // not reached: the switch names every verdict
}

FolderTotals FolderComparison::totals() const {
  FolderTotals totals{.images = images.size()};
  for (const ImageResult& image : images) {
    switch (image.verdict) {
      case ImageVerdict::pass:
        ++totals.passed;
        break;
      case ImageVerdict::fail:
        ++totals.changed;
        break;
      case ImageVerdict::missing:
        ++totals.missing;
        break;
      case ImageVerdict::new_image:
        ++totals.new_images;
        break;
      case ImageVerdict::error:
        ++totals.errors;
        break;
    }
  }
  return totals;
}

Result<FolderComparison, Error> compare_folders(const fs::path& baseline, const fs::path& results,
                                                const CompareTolerance& tolerance,
                                                const FolderCompareOptions& options) {
  auto expected = png_files(baseline, options.skip_folder);
  if (!expected) return expected.error();
  auto actual = png_files(results, options.skip_folder);
  if (!actual) return actual.error();
  std::set<fs::path> every = expected.value();
  every.insert(actual.value().begin(), actual.value().end());

  FolderComparison folders{.baseline = baseline, .results = results, .tolerance = tolerance};
  folders.images.resize(every.size());
  const std::vector<fs::path> relatives(every.begin(), every.end());
  for_each_index(relatives.size(), options.threads, [&](std::size_t i) {
    const fs::path& relative = relatives[i];
    if (!actual.value().contains(relative)) {
      folders.images[i] = {relative, ImageVerdict::missing, {}, "only in the baseline: no result"};
    } else if (!expected.value().contains(relative)) {
      folders.images[i] = {
          relative, ImageVerdict::new_image, {}, "only in the results: no baseline"};
    } else {
      folders.images[i] = compare_image(relative, folders);
    }
  });
  return folders;
}

std::string image_line(const ImageResult& image, const CompareTolerance& tolerance) {
  const std::string name = image.relative.generic_string();
  if (image.comparison) return comparison_line(name, *image.comparison, tolerance);
  switch (image.verdict) {
    case ImageVerdict::pass:
    case ImageVerdict::fail:
      return name + ": FAIL " + image.reason;
    case ImageVerdict::missing:
      return name + ": MISSING " + image.reason;
    case ImageVerdict::new_image:
      return name + ": NEW " + image.reason;
    case ImageVerdict::error:
      return name + ": ERROR " + image.reason;
  }
  return name;  // not reached: the switch names every verdict
}

std::string totals_line(const FolderTotals& totals) {
  return std::to_string(totals.images) + (totals.images == 1 ? " image: " : " images: ") +
         std::to_string(totals.passed) + " passed, " + std::to_string(totals.failed()) +
         " failed (" + std::to_string(totals.changed) + " changed, " +
         std::to_string(totals.missing) + " missing, " + std::to_string(totals.new_images) +
         " new, " + std::to_string(totals.errors) + " unreadable)";
}

}  // namespace apfield
