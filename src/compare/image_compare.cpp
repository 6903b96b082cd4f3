#include "apfield/compare/image_compare.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <sstream>
#include <vector>

#include "compare_images.h"
#include "comparison_json.h"

#include "apfield/core/number_format.h"

namespace apfield {
namespace {

/// The largest squared YIQ distance between two colours (pixelmatch's constant).
constexpr double kMaxYiqDelta = 35215.0;

/// Rows y - 2 .. y + 2 of one image: what the anti-aliasing test looks at around row y.
class RowWindow {
 public:
  RowWindow(detail::PngRowReader& reader) : reader_(reader), rows_{} {
    for (auto& row : rows_) row.resize(std::size_t{4} * reader.width());
  }

  /// Makes rows up to `y` (clamped to the image) available.
  std::optional<std::string> load_through(std::uint32_t y) {
    while (loaded_ <= std::min(y, reader_.height() - 1)) {
      if (auto error = reader_.read_row(rows_[loaded_ % kRows].data())) return error;
      ++loaded_;
    }
    return std::nullopt;
  }

  const unsigned char* pixel(std::uint32_t x, std::uint32_t y) const {
    return rows_[y % kRows].data() + std::size_t{4} * x;
  }

 private:
  static constexpr std::uint32_t kRows = 5;
  detail::PngRowReader& reader_;
  std::array<std::vector<unsigned char>, kRows> rows_;
  std::uint32_t loaded_ = 0;
};

struct Rgb {
  double r, g, b;
};

/// A colour blended over white by its alpha.
Rgb over_white(const unsigned char* p) {
  const double a = p[3] / 255.0;
  auto blend = [a](unsigned char c) { return 255.0 + (c - 255.0) * a; };
  return {blend(p[0]), blend(p[1]), blend(p[2])};
}

double luma(const Rgb& c) { return c.r * 0.29889531 + c.g * 0.58662247 + c.b * 0.11448223; }

/// Squared perceptual distance in YIQ (Kotsarenko and Ramos), as pixelmatch measures it.
double color_delta(const unsigned char* a, const unsigned char* b) {
  if (std::memcmp(a, b, 4) == 0) return 0.0;
  const Rgb p = over_white(a);
  const Rgb q = over_white(b);
  const double y = luma(p) - luma(q);
  const double i = (p.r * 0.59597799 - p.g * 0.27417610 - p.b * 0.32180189) -
                   (q.r * 0.59597799 - q.g * 0.27417610 - q.b * 0.32180189);
  const double iq = (p.r * 0.21147017 - p.g * 0.52261711 + p.b * 0.31114694) -
                    (q.r * 0.21147017 - q.g * 0.52261711 + q.b * 0.31114694);
  return 0.5053 * y * y + 0.299 * i * i + 0.1957 * iq * iq;
}

double brightness_delta(const unsigned char* a, const unsigned char* b) {
  if (std::memcmp(a, b, 4) == 0) return 0.0;
  return luma(over_white(a)) - luma(over_white(b));
}

class AntialiasingTest {
 public:
  AntialiasingTest(std::uint32_t width, std::uint32_t height) : width_(width), height_(height) {}

  /// Whether pixel (x, y) of `image` looks like anti-aliasing (Vysniauskas 2009, as pixelmatch
  /// applies it): it has both darker and brighter neighbours, few equal ones, and its darkest or
  /// brightest neighbour sits in a flat area in both images.
  bool antialiased(const RowWindow& image, const RowWindow& other, std::uint32_t x,
                   std::uint32_t y) const {
    const unsigned char* centre = image.pixel(x, y);
    int equal = on_edge(x, y) ? 1 : 0;
    double darkest = 0.0;
    double brightest = 0.0;
    std::uint32_t dark_x = 0, dark_y = 0, bright_x = 0, bright_y = 0;
    for (std::uint32_t nx = lo(x); nx <= hi(x, width_); ++nx) {
      for (std::uint32_t ny = lo(y); ny <= hi(y, height_); ++ny) {
        if (nx == x && ny == y) continue;
        const double delta = brightness_delta(centre, image.pixel(nx, ny));
        if (delta == 0.0) {
          if (++equal > 2) return false;
        } else if (delta < darkest) {
          darkest = delta;
          dark_x = nx;
          dark_y = ny;
        } else if (delta > brightest) {
          brightest = delta;
          bright_x = nx;
          bright_y = ny;
        }
      }
    }
    if (darkest == 0.0 || brightest == 0.0) return false;
    return (flat(image, dark_x, dark_y) && flat(other, dark_x, dark_y)) ||
           (flat(image, bright_x, bright_y) && flat(other, bright_x, bright_y));
  }

 private:
  static std::uint32_t lo(std::uint32_t v) { return v > 0 ? v - 1 : 0; }
  static std::uint32_t hi(std::uint32_t v, std::uint32_t size) { return std::min(v + 1, size - 1); }
  bool on_edge(std::uint32_t x, std::uint32_t y) const {
    return x == 0 || y == 0 || x + 1 == width_ || y + 1 == height_;
  }

  /// Three or more neighbours of exactly the same colour.
  bool flat(const RowWindow& image, std::uint32_t x, std::uint32_t y) const {
    const unsigned char* centre = image.pixel(x, y);
    int equal = on_edge(x, y) ? 1 : 0;
    for (std::uint32_t nx = lo(x); nx <= hi(x, width_); ++nx) {
      for (std::uint32_t ny = lo(y); ny <= hi(y, height_); ++ny) {
        if (nx == x && ny == y) continue;
        if (std::memcmp(centre, image.pixel(nx, ny), 4) == 0 && ++equal > 2) return true;
      }
    }
    return false;
  }

  std::uint32_t width_;
  std::uint32_t height_;
};

/// The composite's three panels are separated by this many grey pixels.
constexpr std::uint32_t kGap = 6;

void put(unsigned char* rgb, std::uint32_t x, const Rgb& c) {
  rgb[3 * x] = static_cast<unsigned char>(std::lround(std::clamp(c.r, 0.0, 255.0)));
  rgb[3 * x + 1] = static_cast<unsigned char>(std::lround(std::clamp(c.g, 0.0, 255.0)));
  rgb[3 * x + 2] = static_cast<unsigned char>(std::lround(std::clamp(c.b, 0.0, 255.0)));
}

Error unreadable(const std::string& name, const std::string& what) {
  return {ErrorKind::bad_input, name + ": " + what};
}

std::string fixed(double value, int decimals) {
  std::ostringstream text;
  text.setf(std::ios::fixed);
  text.precision(decimals);
  text << value;
  return text.str();
}

}  // namespace

namespace detail {

Result<Comparison, Error> compare_images(const NamedImage& expected, const NamedImage& actual,
                                         const CompareTolerance& tolerance,
                                         const std::optional<std::filesystem::path>& diff_file,
                                         DiffPanels panels) {
  PngRowReader& a = expected.reader;
  PngRowReader& b = actual.reader;
  if (a.width() != b.width() || a.height() != b.height()) {
    return Error{ErrorKind::runtime_failure, "sizes differ: expected " + std::to_string(a.width()) +
                                                 " x " + std::to_string(a.height()) +
                                                 " px, actual " + std::to_string(b.width()) +
                                                 " x " + std::to_string(b.height()) + " px"};
  }
  const std::uint32_t width = a.width();
  const std::uint32_t height = a.height();
  const bool all_panels = panels == DiffPanels::expected_actual_difference;
  const std::uint32_t diff_width = all_panels ? 3 * width + 2 * kGap : width;
  const std::uint32_t difference_at = all_panels ? 2 * (width + kGap) : 0;
  std::unique_ptr<PngRowWriter> diff;
  if (diff_file) {
    auto opened = PngRowWriter::open(*diff_file, diff_width, height);
    if (!opened) return Error{ErrorKind::runtime_failure, opened.error()};
    diff = std::move(opened).value();
  }

  RowWindow first(a);
  RowWindow second(b);
  const AntialiasingTest antialiasing(width, height);
  const double max_delta = kMaxYiqDelta * tolerance.pixel_threshold * tolerance.pixel_threshold;
  std::vector<unsigned char> composite(std::size_t{3} * diff_width, 200);
  std::uint64_t rgb_squares = 0;
  std::uint64_t alpha_squares = 0;
  bool opaque = true;
  Comparison result{.width = width, .height = height};
  for (std::uint32_t y = 0; y < height; ++y) {
    if (auto error = first.load_through(y + 2)) return unreadable(expected.name, *error);
    if (auto error = second.load_through(y + 2)) return unreadable(actual.name, *error);
    for (std::uint32_t x = 0; x < width; ++x) {
      const unsigned char* p = first.pixel(x, y);
      const unsigned char* q = second.pixel(x, y);
      for (int c = 0; c < 3; ++c) {
        const int d = p[c] - q[c];
        rgb_squares += static_cast<std::uint64_t>(d * d);
      }
      const int d_alpha = p[3] - q[3];
      alpha_squares += static_cast<std::uint64_t>(d_alpha * d_alpha);
      opaque = opaque && p[3] == 255 && q[3] == 255;

      Rgb marked{0, 0, 0};
      bool changed = false;
      if (color_delta(p, q) > max_delta) {
        changed = true;
        if (antialiasing.antialiased(first, second, x, y) ||
            antialiasing.antialiased(second, first, x, y)) {
          ++result.antialiased_pixels;
          marked = {255, 200, 0};
        } else {
          ++result.diff_pixels;
          marked = {230, 0, 0};
        }
      }
      if (diff) {
        if (all_panels) {
          put(composite.data(), x, over_white(p));
          put(composite.data(), width + kGap + x, over_white(q));
        }
        const double faded = 255.0 + (luma(over_white(p)) - 255.0) * 0.15;
        put(composite.data(), difference_at + x, changed ? marked : Rgb{faded, faded, faded});
      }
    }
    if (diff) {
      if (auto error = diff->write_row(composite.data())) {
        return Error{ErrorKind::runtime_failure, *error};
      }
    }
  }
  if (diff) {
    if (auto error = diff->finish()) return Error{ErrorKind::runtime_failure, *error};
  }
  const double pixels = static_cast<double>(width) * height;
  const double channels = opaque ? 3.0 : 4.0;
  const double squares = static_cast<double>(rgb_squares + (opaque ? 0 : alpha_squares));
  result.rms = pixels > 0 ? std::sqrt(squares / (pixels * channels)) : 0.0;
  result.diff_ratio = pixels > 0 ? static_cast<double>(result.diff_pixels) / pixels : 0.0;
  result.passed = result.rms <= tolerance.rms && result.diff_pixels <= tolerance.max_diff_pixels &&
                  result.diff_ratio <= tolerance.max_diff_ratio;
  return result;
}

}  // namespace detail

Result<Comparison, Error> detail::compare_files(
    const std::filesystem::path& expected, const std::filesystem::path& actual,
    const CompareTolerance& tolerance, const std::optional<std::filesystem::path>& diff_file,
    DiffPanels panels) {
  auto expected_reader = PngRowReader::open(expected);
  if (!expected_reader) return unreadable(expected.string(), expected_reader.error());
  auto actual_reader = PngRowReader::open(actual);
  if (!actual_reader) return unreadable(actual.string(), actual_reader.error());
  return compare_images({*expected_reader.value(), expected.string()},
                        {*actual_reader.value(), actual.string()}, tolerance, diff_file, panels);
}

Result<Comparison, Error> compare_png_files(const std::filesystem::path& expected,
                                            const std::filesystem::path& actual,
                                            const CompareTolerance& tolerance,
                                            const std::optional<std::filesystem::path>& diff_file) {
  return detail::compare_files(expected, actual, tolerance, diff_file);
}

std::string comparison_details(const Comparison& comparison, const CompareTolerance& tolerance) {
  std::string details = "rms=" + fixed(comparison.rms, 3) + " (tol " + readable(tolerance.rms) +
                        "), " + std::to_string(comparison.diff_pixels) + " px (" +
                        fixed(100.0 * comparison.diff_ratio, 2) + "%) differ (max " +
                        std::to_string(tolerance.max_diff_pixels) + ")";
  if (comparison.antialiased_pixels > 0) {
    details += ", " + std::to_string(comparison.antialiased_pixels) + " anti-aliased px ignored";
  }
  return details;
}

std::string comparison_line(const std::string& name, const Comparison& comparison,
                            const CompareTolerance& tolerance) {
  return name + ": " + (comparison.passed ? "PASS " : "FAIL ") +
         comparison_details(comparison, tolerance);
}

namespace detail {

nlohmann::ordered_json tolerance_json(const CompareTolerance& tolerance) {
  return {{"rms", tolerance.rms},
          {"max_diff_pixels", tolerance.max_diff_pixels},
          {"max_diff_ratio", tolerance.max_diff_ratio},
          {"pixel_threshold", tolerance.pixel_threshold}};
}

nlohmann::ordered_json measurements_json(const Comparison& comparison) {
  return {{"width", comparison.width},
          {"height", comparison.height},
          {"rms", comparison.rms},
          {"diff_pixels", comparison.diff_pixels},
          {"diff_ratio", comparison.diff_ratio},
          {"antialiased_pixels", comparison.antialiased_pixels}};
}

}  // namespace detail

std::string comparison_json(const std::string& name, const Comparison& comparison,
                            const CompareTolerance& tolerance) {
  nlohmann::ordered_json json{{"name", name}, {"verdict", comparison.passed ? "pass" : "fail"}};
  json.update(detail::measurements_json(comparison));
  json["tolerance"] = detail::tolerance_json(tolerance);
  return json.dump(2) + "\n";
}

std::string comparison_failure_json(const std::string& name, const Error& error) {
  const bool unreadable = error.kind == ErrorKind::bad_input;
  const nlohmann::ordered_json json{
      {"name", name}, {"verdict", unreadable ? "error" : "fail"}, {"error", to_string(error)}};
  return json.dump(2) + "\n";
}

}  // namespace apfield
