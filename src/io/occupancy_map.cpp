#include "apfield/io/occupancy_map.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>

#include "map_image.h"
#include "map_png_reader.h"
#include "pgm_reader.h"
#include "yaml_reader.h"

#include "apfield/core/number_format.h"
#include "apfield/io/scenario_file.h"

namespace apfield {
namespace {

/// map_server's `mode`: how a pixel's shade becomes a cell (docs/scenarios.md).
enum class MapMode { trinary, scale, raw };

/// What a map's YAML file says, checked.
struct MapDescription {
  std::filesystem::path image;
  YAML::Mark image_mark;
  double resolution = 0.0;
  Vec2 origin = Vec2::Zero();
  bool negate = false;
  double occupied_thresh = 0.0;
  double free_thresh = 0.0;
  MapMode mode = MapMode::trinary;
};

bool read_negate(const detail::YamlReader& reader, const YAML::Node& node) {
  // map_server writes 0 or 1; Nav2 takes true and false too.
  if (node.IsScalar() && (node.Scalar() == "0" || node.Scalar() == "1"))
    return node.Scalar() == "1";
  return reader.boolean(node, "negate");
}

double read_threshold(const detail::YamlReader& reader, const YAML::Node& root,
                      const std::string& key) {
  const YAML::Node node = reader.required(root, "", key);
  const double value = reader.number(node, key);
  if (!(value >= 0.0 && value <= 1.0)) {
    reader.fail(node, key,
                "must be from 0 to 1 (a fraction of full occupancy), got " + shortest(value));
  }
  return value;
}

MapMode read_mode(const detail::YamlReader& reader, const YAML::Node& root) {
  const YAML::Node node = root["mode"];
  if (!node) return MapMode::trinary;
  const std::string mode = reader.choice(node, "mode", {"trinary", "scale", "raw"});
  if (mode == "scale") return MapMode::scale;
  return mode == "raw" ? MapMode::raw : MapMode::trinary;
}

Vec2 read_origin(const detail::YamlReader& reader, const YAML::Node& root) {
  const YAML::Node node = reader.required(root, "", "origin");
  const std::vector<double> pose = reader.numbers(node, "origin", 3, "[x, y, yaw]");
  if (pose[2] != 0.0) {
    reader.fail(node, "origin",
                "a rotated map (yaw " + shortest(pose[2]) +
                    " rad) is not supported yet; give yaw 0 and rotate the image instead");
  }
  return {pose[0], pose[1]};
}

MapDescription read_description(const detail::YamlReader& reader, const YAML::Node& root,
                                const std::filesystem::path& yaml_file) {
  if (!root.IsMap()) {
    reader.fail(root, "",
                "expected a map_server mapping (image, resolution, origin, ...), got " +
                    detail::describe(root));
  }
  MapDescription map;
  const YAML::Node image = reader.required(root, "", "image");
  map.image = reader.text(image, "image");
  if (map.image.empty()) reader.fail(image, "image", "must name an image file");
  if (map.image.is_relative()) map.image = yaml_file.parent_path() / map.image;
  map.image_mark = image.Mark();
  map.resolution = reader.positive(reader.required(root, "", "resolution"), "resolution");
  map.origin = read_origin(reader, root);
  map.negate = read_negate(reader, reader.required(root, "", "negate"));
  map.occupied_thresh = read_threshold(reader, root, "occupied_thresh");
  map.free_thresh = read_threshold(reader, root, "free_thresh");
  if (map.free_thresh >= map.occupied_thresh) {
    reader.fail(root["free_thresh"], "free_thresh",
                "must be less than occupied_thresh (" + shortest(map.occupied_thresh) + "), got " +
                    shortest(map.free_thresh));
  }
  map.mode = read_mode(reader, root);
  return map;
}

/// Turns each pixel into a cell as Nav2's map_io does (docs/scenarios.md, "Occupancy maps").
class CellClassifier final : public detail::ImageRowSink {
 public:
  CellClassifier(const MapDescription& map, OccupancyGrid& grid) : map_(map), grid_(grid) {}

  void start(const detail::ImageShape& shape) override {
    shape_ = shape;
    grid_.width = shape.width;
    grid_.height = shape.height;
    grid_.cells.assign(
        static_cast<std::size_t>(shape.width) * static_cast<std::size_t>(shape.height),
        Cell::unknown);
  }

  void take_row(int row, std::span<const std::uint16_t> samples) override {
    const auto channels = static_cast<std::size_t>(shape_.channels);
    // The image's top row is the grid's last.
    const std::size_t first =
        static_cast<std::size_t>(shape_.height - 1 - row) * static_cast<std::size_t>(shape_.width);
    for (std::size_t x = 0; x < static_cast<std::size_t>(shape_.width); ++x) {
      grid_.cells[first + x] = classify(samples.subspan(x * channels, channels));
    }
  }

 private:
  Cell classify(std::span<const std::uint16_t> pixel) const {
    const bool has_alpha = pixel.size() == 2 || pixel.size() == 4;
    const double max = shape_.max_value;
    const double alpha = has_alpha ? pixel.back() : max;
    // Red, green and blue, a grey sample standing for all three, as GraphicsMagick gives them.
    const bool grey = pixel.size() <= 2;
    const double colour_sum =
        grey ? 3.0 * pixel[0] : static_cast<double>(pixel[0]) + pixel[1] + pixel[2];
    switch (map_.mode) {
      case MapMode::trinary: {
        // Nav2 averages the alpha (opacity) in with the colour channels in trinary mode.
        const double shade = has_alpha ? (colour_sum + alpha) / 4.0 / max : colour_sum / 3.0 / max;
        return by_thresholds(map_.negate ? shade : 1.0 - shade);
      }
      case MapMode::scale: {
        if (alpha != max) return Cell::unknown;
        const double shade = colour_sum / 3.0 / max;
        return by_thresholds(map_.negate ? shade : 1.0 - shade);
      }
      case MapMode::raw: {
        // The value is the occupancy in percent; negate does not apply, as in Nav2.
        const double percent = std::round(colour_sum / 3.0 / max * 255.0);
        if (percent > 100.0) return Cell::unknown;
        return by_thresholds(percent / 100.0);
      }
    }
    return Cell::unknown;
  }

  Cell by_thresholds(double occupancy) const {
    if (occupancy > map_.occupied_thresh) return Cell::occupied;
    if (occupancy < map_.free_thresh) return Cell::free;
    return Cell::unknown;
  }

  const MapDescription& map_;
  OccupancyGrid& grid_;
  detail::ImageShape shape_;
};

/// Reads the image by what its first bytes say it is, whatever its name.
std::optional<std::string> read_image(const std::filesystem::path& image,
                                      detail::ImageRowSink& sink) {
  std::ifstream in(image, std::ios::binary);
  if (!in) return "cannot be opened for reading";
  const int first = in.peek();
  if (first == 'P') return detail::read_pgm(in, sink);
  in.close();
  if (first != 0x89) return "is neither a PGM (P5 or P2) nor a PNG image";
  const std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(image.c_str(), "rb"),
                                                             &std::fclose);
  if (!file) return "cannot be opened for reading";
  return detail::read_map_png(file.get(), sink);
}

Result<OccupancyGrid, Error> read_map(const detail::YamlReader& reader, const YAML::Node& root,
                                      const std::filesystem::path& yaml_file) {
  const MapDescription map = read_description(reader, root, yaml_file);
  std::error_code status;
  if (!std::filesystem::is_regular_file(map.image, status)) {
    reader.fail_at(map.image_mark, "image: " + map.image.string() + ": no such file");
  }
  OccupancyGrid grid;
  grid.resolution = map.resolution;
  grid.origin = map.origin;
  CellClassifier classifier(map, grid);
  if (auto problem = read_image(map.image, classifier)) {
    return input_error({map.image.string(), 0, 0}, *problem);
  }
  return grid;
}

}  // namespace

Result<OccupancyGrid, Error> load_occupancy_map(const std::filesystem::path& yaml_file) {
  const std::string file_name = yaml_file.string();
  std::error_code status;
  if (!std::filesystem::is_regular_file(yaml_file, status)) {
    return input_error({file_name, 0, 0}, "no such file");
  }
  // A map's YAML file is a few lines; the same cap as a scenario's keeps a wrong path cheap.
  if (std::filesystem::file_size(yaml_file, status) > kMaxScenarioFileBytes) {
    return input_error({file_name, 0, 0}, "more than " + std::to_string(kMaxScenarioFileBytes) +
                                              " bytes: not a map_server YAML file");
  }
  std::ifstream in(yaml_file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  try {
    return read_map(detail::YamlReader(file_name, "map file"), YAML::Load(text.str()), yaml_file);
  } catch (const detail::ReadFailure& failure) {
    return failure.error;
  } catch (const YAML::Exception& error) {
    return detail::yaml_syntax_error(file_name, error);
  }
}

}  // namespace apfield
