// libFuzzer target: any bytes as the PGM image of an occupancy map, read as load_occupancy_map
// reads one. Besides a crash, a sanitizer finding or a leak, it is a bug when a refusal has no
// sentence, when the reader hands on a shape beyond kMaxMapCells, rows out of order, of the wrong
// length or with a sample above maxval, or when an image read whole reads differently once written
// again as binary (P5) and as plain (P2) PGM.

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "map_image.h"
#include "pgm_reader.h"

#include "apfield/io/occupancy_map.h"

namespace {

using apfield::detail::ImageShape;

/// Images up to this many samples are also written again and read back; larger ones cost more
/// time than the few extra branches they reach are worth.
constexpr std::size_t kMaxRewrittenSamples = 1 << 16;

[[noreturn]] void fail(const std::string& what) {
  std::fprintf(stderr, "pgm_reader_fuzzer: %s\n", what.c_str());
  std::abort();
}

void expect(bool holds, const std::string& what) {
  if (!holds) fail(what);
}

/// Checks what the reader hands on, and keeps the samples of a small image.
class CheckingSink final : public apfield::detail::ImageRowSink {
 public:
  void start(const ImageShape& shape) override {
    expect(!started_, "start() called twice");
    started_ = true;
    const auto cells =
        static_cast<std::uint64_t>(shape.width) * static_cast<std::uint64_t>(shape.height);
    expect(shape.width > 0 && shape.height > 0 && cells <= apfield::kMaxMapCells,
           "a shape beyond the cell limit was accepted");
    expect(shape.channels == 1 && shape.max_value >= 1 && shape.max_value <= 65535,
           "a PGM shape has other than one channel or a maxval outside 1 to 65535");
    shape_ = shape;
    keep_ = cells <= kMaxRewrittenSamples;
  }

  void take_row(int row, std::span<const std::uint16_t> samples) override {
    expect(started_ && row == rows_, "a row out of order or before start()");
    expect(samples.size() == static_cast<std::size_t>(shape_.width), "a row of the wrong length");
    for (const std::uint16_t sample : samples) {
      expect(sample <= shape_.max_value, "a sample above maxval was handed on");
    }
    if (keep_) samples_.insert(samples_.end(), samples.begin(), samples.end());
    ++rows_;
  }

  bool complete() const { return started_ && rows_ == shape_.height; }
  bool kept() const { return keep_; }
  const ImageShape& shape() const { return shape_; }
  const std::vector<std::uint16_t>& samples() const { return samples_; }

 private:
  bool started_ = false;
  bool keep_ = false;
  int rows_ = 0;
  ImageShape shape_;
  std::vector<std::uint16_t> samples_;
};

std::string header(const char* magic, const ImageShape& shape) {
  return std::string(magic) + "\n" + std::to_string(shape.width) + " " +
         std::to_string(shape.height) + "\n" + std::to_string(shape.max_value) + "\n";
}

std::string as_binary(const ImageShape& shape, const std::vector<std::uint16_t>& samples) {
  std::string pgm = header("P5", shape);
  for (const std::uint16_t sample : samples) {
    if (shape.max_value > 255) pgm += static_cast<char>(sample >> 8);
    pgm += static_cast<char>(sample & 0xff);
  }
  return pgm;
}

std::string as_plain(const ImageShape& shape, const std::vector<std::uint16_t>& samples) {
  std::string pgm = header("P2", shape);
  for (const std::uint16_t sample : samples) pgm += std::to_string(sample) + "\n";
  return pgm;
}

void expect_reads_back(const std::string& pgm, const CheckingSink& original, const char* form) {
  std::istringstream in(pgm);
  CheckingSink again;
  const auto error = apfield::detail::read_pgm(in, again);
  expect(!error && again.complete(), std::string("the image written again as ") + form +
                                         " cannot be read: " + error.value_or(""));
  expect(again.samples() == original.samples(),
         std::string("the image written again as ") + form + " reads differently");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  CheckingSink sink;
  if (const auto error = apfield::detail::read_pgm(in, sink)) {
    expect(error->size() > 10, "a refused PGM has no reason");
    return 0;
  }
  expect(sink.complete(), "a PGM was read without all its rows");
  if (sink.kept()) {
    expect_reads_back(as_binary(sink.shape(), sink.samples()), sink, "P5");
    expect_reads_back(as_plain(sink.shape(), sink.samples()), sink, "P2");
  }
  return 0;
}
