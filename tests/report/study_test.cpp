#include "apfield/report/study.h"

#include <atomic>
#include <cstdlib>

#include "support/lab_fixtures.h"
#include "support/temporary_directory.h"
#include <gtest/gtest.h>

#include "apfield/io/basin_shards.h"

namespace apfield {
namespace {

namespace fs = std::filesystem;

using testing::read_file;
using StudyTest = testing::TemporaryDirectoryTest;

fs::path figure(const std::string& stem) { return testing::figures_dir() / (stem + ".yaml"); }

/// Runs the apfield executable with `arguments` (shell words), its output thrown away; returns
/// its exit code.
int apfield(const std::string& arguments) {
  const std::string command =
      std::string("'") + APFIELD_EXECUTABLE + "' " + arguments + " >/dev/null 2>&1";
  return std::system(command.c_str());
}

std::string quoted(const fs::path& path) { return "'" + path.string() + "'"; }

ScenarioDocument load(const fs::path& file, const SweepRequest& sweep = {}) {
  auto document = load_scenario_document(file, sweep);
  EXPECT_TRUE(document.ok()) << to_string(document.error());
  return std::move(document).value();
}

ScenarioDocument basin(const fs::path& file, const BasinOverrides& overrides) {
  auto document = basin_document(load(file), file.string(), overrides, false);
  EXPECT_TRUE(document.ok()) << document.error().message;
  return std::move(document).value();
}

/// The study's output; fails the test when it failed or stopped.
StudyOutput run(const ScenarioDocument& document, const StudyOptions& options) {
  auto output = run_study(document, options);
  EXPECT_TRUE(output.ok()) << output.error().message;
  EXPECT_TRUE(output.value().has_value());
  return *std::move(output).value();
}

/// The CSV a basin study wrote, still in its temporary file.
std::string basin_csv(const StudyOutput& output) {
  EXPECT_TRUE(output.basin_table);
  return output.basin_table ? read_file(output.basin_table->staged_path()) : "";
}

TEST_F(StudyTest, ABasinDocumentGivesTheFilesTheCliWrites) {
  const fs::path file = figure("fig10_unicycle_two_discs_trajectory");
  fs::create_directories(dir_ / "cli");
  ASSERT_EQ(apfield("basin " + quoted(file) + " --grid 12 --color time --format png,svg --quiet " +
                    "--out " + quoted(dir_ / "cli") + " --csv " + quoted(dir_ / "cli/map.csv")),
            0);
  const StudyOutput output = run(basin(file, {.grid = 12, .coloring = BasinColoring::time}),
                                 {.scenario_file = file,
                                  .out_dir = dir_,
                                  .formats = std::vector{ImageFormat::png, ImageFormat::svg},
                                  .table = dir_ / "map.csv"});
  ASSERT_EQ(output.figures.size(), 2u);
  for (const FileContent& written : output.figures) {
    EXPECT_EQ(written.path.parent_path(), dir_);
    EXPECT_EQ(written.content, read_file(dir_ / "cli" / written.path.filename())) << written.path;
  }
  EXPECT_EQ(basin_csv(output), read_file(dir_ / "cli/map.csv"));
  EXPECT_EQ(output.summary.rfind("Of 144 starts: reached ", 0), 0u) << output.summary;
  EXPECT_EQ(output.notes, std::vector{output.summary});
  ASSERT_TRUE(output.throughput);
  EXPECT_EQ(output.throughput->runs, 144u);
}

TEST_F(StudyTest, ASweepDocumentGivesTheFilesTheCliWrites) {
  const fs::path file = figure("fig03_integrator_trajectory");
  fs::create_directories(dir_ / "cli");
  ASSERT_EQ(apfield("sweep " + quoted(file) + " --set potential.repulsive.weight=1,5,20 " +
                    "--format png --quiet --out " + quoted(dir_ / "cli") + " --csv " +
                    quoted(dir_ / "cli/sweep.csv")),
            0);
  auto document = sweep_document(load(file, {{"potential.repulsive.weight=1,5,20"}, std::nullopt}),
                                 file.string());
  ASSERT_TRUE(document.ok()) << document.error().message;
  const StudyOutput output = run(document.value(), {.scenario_file = file,
                                                    .out_dir = dir_,
                                                    .formats = std::vector{ImageFormat::png},
                                                    .table = dir_ / "sweep.csv"});
  ASSERT_EQ(output.figures.size(), 1u);
  EXPECT_EQ(output.figures[0].content, read_file(dir_ / "cli/fig03_integrator_trajectory.png"));
  ASSERT_TRUE(output.table);
  EXPECT_EQ(output.table->content, read_file(dir_ / "cli/sweep.csv"));
  EXPECT_EQ(output.runs.size(), 3u);
  EXPECT_EQ(output.summary.rfind("3 runs: ", 0), 0u) << output.summary;
}

TEST_F(StudyTest, WithoutRunJsonTheRecordsHaveNoJsonAndTheFiguresAreTheSame) {
  const fs::path file = figure("fig10_unicycle_two_discs_trajectory");
  const ScenarioDocument document = load(file);
  const StudyOptions with_json{
      .scenario_file = file, .out_dir = dir_, .formats = std::vector{ImageFormat::png}};
  StudyOptions without_json = with_json;
  without_json.run_json = false;
  const StudyOutput full = run(document, with_json);
  const StudyOutput lean = run(document, without_json);
  ASSERT_EQ(full.runs.size(), 1u);
  ASSERT_EQ(lean.runs.size(), 1u);
  EXPECT_NE(full.runs[0].json.find("\"critical_points\""), std::string::npos);
  EXPECT_TRUE(lean.runs[0].json.empty());
  EXPECT_EQ(lean.runs[0].outcome, full.runs[0].outcome);
  EXPECT_EQ(lean.runs[0].outcome_time, full.runs[0].outcome_time);
  ASSERT_EQ(lean.figures.size(), 1u);
  ASSERT_EQ(full.figures.size(), 1u);
  EXPECT_EQ(lean.figures[0].content, full.figures[0].content);
}

TEST_F(StudyTest, MergedShardFilesAreTheWholeMap) {
  const fs::path file = figure("fig10_unicycle_two_discs_trajectory");
  const ScenarioDocument document = basin(file, {.grid = 9});
  const StudyOutput whole = run(document, {.scenario_file = file, .table = dir_ / "map.csv"});
  std::vector<fs::path> shards;
  for (int k : {2, 0, 1}) {
    const fs::path csv = dir_ / ("shard" + std::to_string(k + 1) + ".csv");
    StudyOutput shard =
        run(document, {.scenario_file = file, .table = csv, .cells = SimulatedCells{Shard{k, 3}}});
    EXPECT_TRUE(shard.figures.empty());
    ASSERT_TRUE(shard.shard_identity);
    EXPECT_EQ(shard.shard_identity->path,
              dir_ / ("shard" + std::to_string(k + 1) + ".csv.meta.json"));
    std::vector<StagedFile> staged;
    staged.push_back(std::move(*shard.basin_table));
    ASSERT_FALSE(write_files_atomically({*shard.shard_identity}, std::move(staged)));
    const auto identity = load_shard_identity(csv);
    ASSERT_TRUE(identity.ok()) << to_string(identity.error());
    EXPECT_EQ(identity.value().scenario_sha256, sha256_hex(document.text));
    EXPECT_EQ(identity.value().bytes, fs::file_size(csv));
    shards.push_back(csv);
  }
  const StudyOutput drawn = run(document, {.scenario_file = file,
                                           .out_dir = dir_,
                                           .formats = std::vector{ImageFormat::png},
                                           .table = dir_ / "merged.csv",
                                           .cells = MergedCells{shards, 9}});
  EXPECT_EQ(basin_csv(drawn), basin_csv(whole));
  EXPECT_EQ(drawn.summary, whole.summary);
  const auto other = run_study(basin(figure("fig09_unicycle_disc_trajectory"), {.grid = 9}),
                               {.scenario_file = file, .cells = MergedCells{shards, 9}});
  ASSERT_FALSE(other.ok());
  EXPECT_NE(other.error().message.find("another scenario"), std::string::npos)
      << other.error().message;
}

TEST_F(StudyTest, AStopFlagEndsABasinMapWithNothing) {
  const fs::path file = figure("fig10_unicycle_two_discs_trajectory");
  const std::atomic<bool> stop{true};
  const auto output = run_study(basin(file, {.grid = 200}),
                                {.scenario_file = file, .out_dir = dir_, .stop = &stop});
  ASSERT_TRUE(output.ok()) << output.error().message;
  EXPECT_FALSE(output.value().has_value());
}

TEST(BasinDocument, RefusesWhatABasinMapCannotDraw) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"sweep_q3_4_beta_ratio", "a basin map draws one scenario"},
      {"study_q3_4_beta_ratio", "a basin map draws one scenario"},
      {"fig10_unicycle_two_discs_trajectory", "--grid N is required"},
  };
  for (const auto& [stem, says] : cases) {
    const auto document = basin_document(load(figure(stem)), stem, {}, false);
    ASSERT_FALSE(document.ok()) << stem;
    EXPECT_EQ(document.error().kind, ErrorKind::bad_input);
    EXPECT_NE(document.error().message.find(says), std::string::npos) << document.error().message;
  }
  const auto integrator = basin_document(load(figure("fig03_integrator_trajectory")), "fig03",
                                         {.grid = 10, .heading = 1.0}, false);
  ASSERT_FALSE(integrator.ok());
  EXPECT_EQ(integrator.error().message,
            "fig03: --heading and --headings are for a unicycle; this scenario's robot is an "
            "integrator");
  const auto both = basin_document(load(figure("fig10_unicycle_two_discs_trajectory")), "fig10",
                                   {.grid = 10, .heading = 1.0, .headings = 4}, false);
  ASSERT_FALSE(both.ok());
  EXPECT_EQ(both.error().message, "give --heading or --headings, not both");
  EXPECT_TRUE(
      basin_document(load(figure("fig10_unicycle_two_discs_trajectory")), "fig10", {}, true).ok());
}

TEST(BasinDocument, CommandLineOptionsReplaceTheBasinSection) {
  const auto document = basin_document(load(figure("basin_two_discs_unicycle_headings")), "b",
                                       {.grid = 7, .heading = 0.5}, false);
  ASSERT_TRUE(document.ok()) << document.error().message;
  const BasinSpec& spec = std::get<BasinSpec>(document.value().study);
  EXPECT_EQ(spec.grid, 7);
  EXPECT_EQ(spec.heading, 0.5);
  EXPECT_EQ(spec.headings, 1);
}

}  // namespace
}  // namespace apfield
