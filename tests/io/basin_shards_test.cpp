#include "apfield/io/basin_shards.h"

#include <fstream>

#include "support/temporary_directory.h"
#include <gtest/gtest.h>

#include "apfield/io/study_output.h"

namespace apfield {
namespace {

namespace fs = std::filesystem;

constexpr std::string_view kHash =
    "246fd13bbc68b5c22622ac3afc2016f031bf25b0c332e6c06ad2582764253e25";

/// Shards of a 4 x 4 map written the way apfield basin --shard writes them: cell c reached at
/// step c, so that every row differs.
class BasinShards : public testing::TemporaryDirectoryTest {
 protected:
  static constexpr int kGrid = 4;
  static constexpr Workspace kWorkspace{0, 10, 0, 10};

  /// Writes shard `index` of `count` as shardK.csv with its sidecar; returns the CSV's path.
  fs::path write_shard(int index, int count, std::optional<double> heading = std::nullopt) {
    const IndexRange cells = shard_range(kGrid * kGrid, {index, count});
    std::string csv = basin_csv_header() + "\n";
    for (std::size_t c = cells.begin; c < cells.end; ++c) {
      RunSummary run{.outcome = Outcome::reached, .outcome_step = static_cast<int>(c)};
      run.metrics.time_to_reach = 0.01 * static_cast<double>(c);
      csv += basin_csv_row(cell_center(kWorkspace, kGrid, c), run, 0.01);
    }
    Crc32 crc;
    crc.update(csv);
    const ShardIdentity identity{.scenario_sha256 = std::string(kHash),
                                 .grid = kGrid,
                                 .heading = heading,
                                 .headings = 1,
                                 .shard = {index, count},
                                 .rows = cells.size(),
                                 .bytes = csv.size(),
                                 .crc32 = crc.value()};
    const fs::path file = dir_ / ("shard" + std::to_string(index + 1) + ".csv");
    std::ofstream(file, std::ios::binary) << csv;
    std::ofstream(shard_sidecar_path(file), std::ios::binary) << shard_sidecar_json(identity);
    return file;
  }

  std::vector<fs::path> write_shards(int count) {
    std::vector<fs::path> files;
    for (int k = 0; k < count; ++k) files.push_back(write_shard(k, count));
    return files;
  }

  static MergeRequest request() {
    return {.scenario_file = "s.yaml", .scenario_sha256 = std::string(kHash)};
  }

  /// The message check_shard_set, then merge_shards, gives; "" when they merge.
  static std::string refusal(const std::vector<fs::path>& files,
                             const MergeRequest& asked = request()) {
    const auto set = check_shard_set(files, asked);
    if (!set) {
      EXPECT_EQ(set.error().kind, ErrorKind::bad_input);
      return to_string(set.error());
    }
    const auto map = merge_shards(set.value(), nullptr);
    if (map) return "";
    EXPECT_EQ(map.error().kind, ErrorKind::bad_input);
    return to_string(map.error());
  }

  static void overwrite(const fs::path& file, std::size_t at, std::string_view bytes) {
    std::fstream stream(file, std::ios::in | std::ios::out | std::ios::binary);
    stream.seekp(static_cast<std::streamoff>(at));
    stream.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  }
};

TEST_F(BasinShards, MergeInCellOrderIntoTheWholeCsv) {
  std::vector<fs::path> files = write_shards(3);
  std::swap(files[0], files[2]);
  const auto set = check_shard_set(files, request());
  ASSERT_TRUE(set.ok()) << to_string(set.error());
  EXPECT_EQ(set.value().grid, kGrid);
  EXPECT_EQ(set.value().files.front(), dir_ / "shard1.csv");
  auto staged = StagedFile::create(dir_ / "map.csv");
  ASSERT_TRUE(staged.ok());
  StagedFile csv = std::move(staged).value();
  const auto map = merge_shards(set.value(), &csv);
  ASSERT_TRUE(map.ok()) << to_string(map.error());
  ASSERT_EQ(map.value().cells.size(), 16u);
  for (std::size_t c = 0; c < 16; ++c) {
    EXPECT_EQ(map.value().cells[c].outcome, Outcome::reached);
    EXPECT_EQ(map.value().cells[c].time_to_reach, 0.01 * static_cast<double>(c)) << c;
  }
  std::string whole = basin_csv_header() + "\n";
  for (std::size_t c = 0; c < 16; ++c) {
    RunSummary run{.outcome = Outcome::reached, .outcome_step = static_cast<int>(c)};
    run.metrics.time_to_reach = 0.01 * static_cast<double>(c);
    whole += basin_csv_row(cell_center(kWorkspace, kGrid, c), run, 0.01);
  }
  EXPECT_EQ(testing::read_file(csv.staged_path()), whole);
}

TEST_F(BasinShards, NameTheMissingShardsByNumber) {
  std::vector<fs::path> files = write_shards(16);
  const std::vector<fs::path> first_nine(files.begin(), files.begin() + 9);
  EXPECT_NE(refusal(first_nine).find("shards 10\u201316 of 16 are missing"), std::string::npos)
      << refusal(first_nine);
  const std::vector<fs::path> gaps{files[0],  files[2],  files[3],  files[7],  files[8], files[9],
                                   files[10], files[11], files[12], files[13], files[14]};
  EXPECT_NE(refusal(gaps).find("shards 2, 5\u20137 and 16 of 16 are missing"), std::string::npos)
      << refusal(gaps);
  files.erase(files.begin() + 4);
  EXPECT_NE(refusal(files).find("shard 5 of 16 is missing"), std::string::npos) << refusal(files);
}

TEST_F(BasinShards, RefuseAShardGivenTwice) {
  std::vector<fs::path> files = write_shards(3);
  fs::copy_file(files[1], dir_ / "copy.csv");
  fs::copy_file(shard_sidecar_path(files[1]), dir_ / "copy.csv.meta.json");
  files.push_back(dir_ / "copy.csv");
  EXPECT_NE(refusal(files).find("shard2.csv and " + (dir_ / "copy.csv").string() +
                                " are both shard 2 of 3"),
            std::string::npos)
      << refusal(files);
}

TEST_F(BasinShards, RefuseShardsOfAnotherScenarioGridOrHeading) {
  const std::vector<fs::path> files = write_shards(2);
  MergeRequest other = request();
  other.scenario_sha256 = std::string(64, 'a');
  EXPECT_NE(refusal(files, other)
                .find("shard1.csv was made from a scenario file with SHA-256 "
                      "246fd13bbc68..., not from s.yaml"),
            std::string::npos)
      << refusal(files, other);
  MergeRequest grid = request();
  grid.grid = 5;
  EXPECT_NE(refusal(files, grid).find("shard1.csv holds cells of a 4 x 4 map, not of --grid 5"),
            std::string::npos)
      << refusal(files, grid);
  MergeRequest headings = request();
  headings.headings = 8;
  EXPECT_NE(
      refusal(files, headings).find("made with the scenario's start heading, not with 8 headings"),
      std::string::npos)
      << refusal(files, headings);
  const fs::path turned = write_shard(1, 2, 0.5);
  EXPECT_NE(refusal({files[0], turned}).find("shard2.csv was made with heading 0.5 rad"),
            std::string::npos)
      << refusal({files[0], turned});
  const fs::path of_three = write_shard(1, 3);
  EXPECT_NE(refusal({files[0], of_three}).find("is one of 3 shards"), std::string::npos)
      << refusal({files[0], of_three});
}

TEST_F(BasinShards, RefuseATruncatedShard) {
  const std::vector<fs::path> files = write_shards(2);
  const auto size = fs::file_size(files[1]);
  fs::resize_file(files[1], size - 10);
  EXPECT_NE(refusal(files).find("shard2.csv is cut short: it has " + std::to_string(size - 10) +
                                " of the " + std::to_string(size) + " bytes apfield wrote"),
            std::string::npos)
      << refusal(files);
}

TEST_F(BasinShards, RefuseAShardWhoseRowsWereEdited) {
  const std::vector<fs::path> files = write_shards(2);
  const std::string text = testing::read_file(files[1]);
  overwrite(files[1], text.find("reached"), "stalled");  // the same length: only the CRC tells
  EXPECT_NE(refusal(files).find("shard2.csv was changed since apfield wrote it: its CRC-32 is "),
            std::string::npos)
      << refusal(files);
}

TEST_F(BasinShards, RefuseACsvWithoutItsSidecarOrWithAForeignOne) {
  const std::vector<fs::path> files = write_shards(2);
  fs::remove(shard_sidecar_path(files[1]));
  EXPECT_NE(refusal(files).find("shard2.csv: no shard2.csv.meta.json beside it"), std::string::npos)
      << refusal(files);
  std::ofstream(shard_sidecar_path(files[1])) << "{\"format\": \"apfield basin shard 1\"}";
  EXPECT_NE(refusal(files).find("shard2.csv.meta.json: has no \"scenario_sha256\""),
            std::string::npos)
      << refusal(files);
  std::ofstream(shard_sidecar_path(files[1])) << "{\"format\": ";
  EXPECT_NE(refusal(files).find("shard2.csv.meta.json: not JSON"), std::string::npos)
      << refusal(files);
}

TEST_F(BasinShards, TheWriterWritesRowsInOrderAndCountsThem) {
  std::vector<RunSummary> runs(20'000);
  for (std::size_t i = 0; i < runs.size(); ++i) {
    runs[i].outcome_step = static_cast<int>(i % 300);
    runs[i].metrics.path_length = 1.0 / static_cast<double>(i + 1);
  }
  std::string expected = basin_csv_header() + "\n";
  for (std::size_t i = 0; i < runs.size(); ++i) {
    expected += basin_csv_row(cell_center(kWorkspace, 400, 7 + i), runs[i], 0.01);
  }
  auto created = BasinCsvWriter::create(dir_ / "map.csv");
  ASSERT_TRUE(created.ok());
  BasinCsvWriter writer = std::move(created).value();
  const std::span<const RunSummary> all(runs);
  ASSERT_FALSE(writer.append_rows(kWorkspace, 400, 7, all.first(9000), 0.01));
  ASSERT_FALSE(writer.append_rows(kWorkspace, 400, 9007, all.subspan(9000), 0.01));
  EXPECT_EQ(writer.rows(), runs.size());
  EXPECT_EQ(writer.bytes(), expected.size());
  Crc32 crc;
  crc.update(expected);
  EXPECT_EQ(writer.crc32(), crc.value());
  const StagedFile file = std::move(writer).release();
  EXPECT_EQ(testing::read_file(file.staged_path()), expected);
}

TEST_F(BasinShards, SidecarsReadBackWhatWasWritten) {
  const fs::path file = write_shard(1, 3, -0.25);
  const auto identity = load_shard_identity(file);
  ASSERT_TRUE(identity.ok()) << to_string(identity.error());
  EXPECT_EQ(identity.value().scenario_sha256, kHash);
  EXPECT_EQ(identity.value().grid, kGrid);
  EXPECT_EQ(identity.value().heading, -0.25);
  EXPECT_EQ(identity.value().shard.index, 1);
  EXPECT_EQ(identity.value().shard.count, 3);
  EXPECT_EQ(identity.value().rows, 5u);
  EXPECT_EQ(identity.value().bytes, fs::file_size(file));
}

}  // namespace
}  // namespace apfield
