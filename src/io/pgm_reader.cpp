#include "pgm_reader.h"

#include <cctype>
#include <cstdint>
#include <string>
#include <vector>

#include "apfield/io/occupancy_map.h"

namespace apfield::detail {
namespace {

/// netpbm's whitespace: blanks, tabs, carriage returns, line feeds, vertical tabs and form feeds.
bool is_whitespace(int c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f';
}

bool is_digit(int c) { return c >= '0' && c <= '9'; }

/// Skips whitespace and, where `comments` allows, comments, up to the next field.
void skip_separators(std::istream& in, bool comments) {
  for (int c = in.peek(); c != std::char_traits<char>::eof(); c = in.peek()) {
    if (is_whitespace(c)) {
      in.get();
    } else if (comments && c == '#') {
      std::string ignored;
      std::getline(in, ignored);
    } else {
      return;
    }
  }
}

/// Reads one unsigned decimal field named `what`; values above `max` are refused as they are read.
std::optional<std::string> read_number(std::istream& in, bool comments, const char* what,
                                       std::uint64_t max, std::uint64_t& value) {
  skip_separators(in, comments);
  const int first = in.peek();
  if (first == std::char_traits<char>::eof()) return std::string("ends before its ") + what;
  if (!is_digit(first)) {
    return std::string("is malformed: expected its ") + what + ", a whole number, and found '" +
           static_cast<char>(first) + "'";
  }
  value = 0;
  while (is_digit(in.peek())) {
    value = value * 10 + static_cast<std::uint64_t>(in.get() - '0');
    if (value > max)
      return std::string("is malformed: its ") + what + " is more than " + std::to_string(max);
  }
  return std::nullopt;
}

struct PgmHeader {
  bool plain = false;  ///< P2 (decimal text) rather than P5 (binary)
  ImageShape shape;
};

std::optional<std::string> read_header(std::istream& in, PgmHeader& header) {
  char magic[2] = {};
  in.read(magic, 2);
  const bool pgm = in.gcount() == 2 && magic[0] == 'P' && (magic[1] == '5' || magic[1] == '2');
  if (!pgm) return "is not a PGM image (it does not start with P5 or P2)";
  header.plain = magic[1] == '2';
  // A side beyond the cell limit is refused as it is read, the product once both are known.
  std::uint64_t width = 0;
  std::uint64_t height = 0;
  std::uint64_t max_value = 0;
  if (auto error = read_number(in, true, "width", kMaxMapCells + 1, width)) return error;
  if (auto error = read_number(in, true, "height", kMaxMapCells + 1, height)) return error;
  if (auto error = check_map_image_size(width, height)) return error;
  if (auto error = read_number(in, true, "maxval", 65535, max_value)) return error;
  if (max_value == 0) return "is malformed: its maxval is 0 (allowed: 1 to 65535)";
  if (!is_whitespace(in.get())) return "is malformed: no whitespace after its maxval";
  header.shape = {.width = static_cast<int>(width),
                  .height = static_cast<int>(height),
                  .channels = 1,
                  .max_value = static_cast<std::uint32_t>(max_value)};
  return std::nullopt;
}

std::string row_error(int row, const ImageShape& shape, const std::string& problem) {
  return "is truncated or malformed: row " + std::to_string(row + 1) + " of " +
         std::to_string(shape.height) + " " + problem;
}

std::optional<std::string> read_binary_rows(std::istream& in, const ImageShape& shape,
                                            ImageRowSink& sink) {
  const std::size_t width = static_cast<std::size_t>(shape.width);
  const std::size_t bytes_per_sample = shape.max_value > 255 ? 2 : 1;
  std::vector<char> bytes(width * bytes_per_sample);
  std::vector<std::uint16_t> samples(width);
  for (int row = 0; row < shape.height; ++row) {
    in.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    if (static_cast<std::size_t>(in.gcount()) != bytes.size()) {
      return row_error(row, shape, "ends early");
    }
    for (std::size_t x = 0; x < width; ++x) {
      const auto byte = [&](std::size_t i) { return static_cast<unsigned char>(bytes[i]); };
      // 16-bit samples are big-endian, most significant byte first.
      samples[x] = bytes_per_sample == 2
                       ? static_cast<std::uint16_t>(byte(2 * x) << 8 | byte(2 * x + 1))
                       : byte(x);
      if (samples[x] > shape.max_value) {
        return row_error(row, shape,
                         "has a sample of " + std::to_string(samples[x]) + ", above the maxval " +
                             std::to_string(shape.max_value));
      }
    }
    sink.take_row(row, samples);
  }
  return std::nullopt;
}

std::optional<std::string> read_plain_rows(std::istream& in, const ImageShape& shape,
                                           ImageRowSink& sink) {
  std::vector<std::uint16_t> samples(static_cast<std::size_t>(shape.width));
  for (int row = 0; row < shape.height; ++row) {
    for (std::uint16_t& sample : samples) {
      std::uint64_t value = 0;
      if (auto error = read_number(in, false, "sample", shape.max_value, value)) {
        return row_error(row, shape, *error);
      }
      sample = static_cast<std::uint16_t>(value);
    }
    sink.take_row(row, samples);
  }
  return std::nullopt;
}

}  // namespace

std::optional<std::string> read_pgm(std::istream& in, ImageRowSink& sink) {
  PgmHeader header;
  if (auto error = read_header(in, header)) return error;
  sink.start(header.shape);
  return header.plain ? read_plain_rows(in, header.shape, sink)
                      : read_binary_rows(in, header.shape, sink);
}

}  // namespace apfield::detail
