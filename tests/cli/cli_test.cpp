#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "support/lab_fixtures.h"
#include "support/temporary_directory.h"
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

namespace apfield {
namespace {

namespace fs = std::filesystem;

struct CommandRun {
  int exit_code = -1;
  std::string out;
  std::string err;
};

using testing::read_file;

/// Runs the apfield executable with `arguments` (shell words), capturing both streams. Tests run
/// in parallel processes, so each capture of stderr gets a file of its own.
CommandRun apfield(const std::string& arguments) {
  std::string err_file = (fs::temp_directory_path() / "apfield_cli_stderr_XXXXXX").string();
  const int fd = ::mkstemp(err_file.data());
  if (fd < 0) return {};
  ::close(fd);
  const std::string command =
      std::string("'") + APFIELD_EXECUTABLE + "' " + arguments + " 2>'" + err_file + "'";
  CommandRun run;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (pipe != nullptr) {
    std::array<char, 4096> buffer{};
    std::size_t n = 0;
    while ((n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0) {
      run.out.append(buffer.data(), n);
    }
    const int status = ::pclose(pipe);
    run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    run.err = read_file(err_file);
  }
  fs::remove(err_file);
  return run;
}

std::string figure(const std::string& stem) {
  return "'" + (testing::figures_dir() / (stem + ".yaml")).string() + "'";
}

class Cli : public testing::TemporaryDirectoryTest {
 protected:
  std::string path(const std::string& name) const { return "'" + (dir_ / name).string() + "'"; }
  bool dir_is_empty() const { return fs::is_empty(dir_); }
};

TEST_F(Cli, VersionAndHelpSucceed) {
  const CommandRun version = apfield("--version");
  EXPECT_EQ(version.exit_code, 0);
  EXPECT_EQ(version.out, "apfield 0.1.0\n");
  const CommandRun help = apfield("--help");
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.out.find("simulate"), std::string::npos);
  EXPECT_NE(help.out.find("Exit codes"), std::string::npos);
  const CommandRun simulate_help = apfield("simulate --help");
  EXPECT_EQ(simulate_help.exit_code, 0);
  EXPECT_NE(simulate_help.out.find("--csv"), std::string::npos);
}

TEST_F(Cli, UsageErrorsExitWithTwo) {
  EXPECT_EQ(apfield("").exit_code, 2);
  EXPECT_EQ(apfield("fly").exit_code, 2);
  EXPECT_EQ(apfield("simulate").exit_code, 2);
  EXPECT_EQ(apfield("simulate " + figure("fig03_integrator_trajectory") + " --bogus").exit_code, 2);
}

TEST_F(Cli, SimulatePrintsASummaryAndWritesBothFiles) {
  const CommandRun run = apfield("simulate " + figure("fig10_unicycle_two_discs_trajectory") +
                                 " --csv " + path("run.csv") + " --json " + path("run.json"));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("max_steps after 299 steps"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("min clearance"), std::string::npos);
  const testing::CsvTable csv = testing::read_csv(dir_ / "run.csv");
  EXPECT_EQ(csv.header.size(), 6u);
  EXPECT_EQ(csv.rows.size(), 300u);
  EXPECT_NE(read_file(dir_ / "run.json").find("\"outcome\": \"max_steps\""), std::string::npos);
}

TEST_F(Cli, ABadScenarioExitsWithTwoNamesTheLineAndWritesNothing) {
  {
    std::ofstream bad(dir_ / "bad.yaml");
    bad << "workspace: [0, 10, 0, 10]\ngoal: [6, 6]\nobstacles: []\nrobot:\n  model: unicylce\n"
           "  start: {position: [2, 1]}\n";
  }
  const CommandRun run = apfield("simulate " + path("bad.yaml") + " --csv " + path("out.csv") +
                                 " --json " + path("out.json"));
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("bad.yaml:5:10: robot.model: 'unicylce' is not one of integrator, "
                         "unicycle"),
            std::string::npos)
      << run.err;
  EXPECT_TRUE(run.out.empty());
  EXPECT_FALSE(fs::exists(dir_ / "out.csv"));
  EXPECT_FALSE(fs::exists(dir_ / "out.json"));
}

TEST_F(Cli, AMissingScenarioExitsWithTwo) {
  const CommandRun run = apfield("simulate " + path("absent.yaml"));
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("absent.yaml: no such file"), std::string::npos) << run.err;
}

TEST_F(Cli, AnUnwritableOutputExitsWithOneAndLeavesNothing) {
  const CommandRun run = apfield("simulate " + figure("fig03_integrator_trajectory") + " --csv " +
                                 path("run.csv") + " --json " + path("no/such/dir/run.json"));
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find("run.json"), std::string::npos) << run.err;
  EXPECT_TRUE(dir_is_empty());
}

TEST_F(Cli, TheSameFileForBothOutputsIsAUsageError) {
  const CommandRun run = apfield("simulate " + figure("fig03_integrator_trajectory") + " --csv " +
                                 path("x") + " --json " + path("x"));
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_TRUE(dir_is_empty());
}

TEST_F(Cli, RenderWritesTheRequestedFormats) {
  const CommandRun run = apfield("render " + figure("fig03_integrator_trajectory") + " --out " +
                                 path("") + " --format png,svg");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_TRUE(fs::exists(dir_ / "fig03_integrator_trajectory.png"));
  EXPECT_TRUE(fs::exists(dir_ / "fig03_integrator_trajectory.svg"));
  EXPECT_FALSE(fs::exists(dir_ / "fig03_integrator_trajectory.pdf"));
}

TEST_F(Cli, RenderRejectsAnUnknownFormatAndAMissingFolder) {
  const CommandRun format = apfield("render " + figure("fig03_integrator_trajectory") + " --out " +
                                    path("") + " --format png,gif");
  EXPECT_EQ(format.exit_code, 2);
  EXPECT_NE(format.err.find("'gif' is not one of png, svg, pdf"), std::string::npos) << format.err;
  const CommandRun folder =
      apfield("render " + figure("fig03_integrator_trajectory") + " --out " + path("nowhere"));
  EXPECT_EQ(folder.exit_code, 1);
  EXPECT_TRUE(dir_is_empty());
}

TEST_F(Cli, CompareExitsZeroOneOrTwo) {
  const std::string golden =
      "'" + (fs::path(APFIELD_SNAPSHOTS_DIR) / "fig05_unicycle_trajectory.png").string() + "'";
  const std::string other =
      "'" + (fs::path(APFIELD_SNAPSHOTS_DIR) / "fig04_unicycle_initial_pose.png").string() + "'";
  const CommandRun same = apfield("compare " + golden + " " + golden);
  EXPECT_EQ(same.exit_code, 0) << same.err;
  EXPECT_EQ(same.out,
            "fig05_unicycle_trajectory: PASS rms=0.000 (tol 0), 0 px (0.00%) differ (max 0)\n");

  const CommandRun differs =
      apfield("compare " + golden + " " + other + " --name fig05 --diff " + path("diff.png"));
  EXPECT_EQ(differs.exit_code, 1);
  EXPECT_EQ(differs.out.rfind("fig05: FAIL rms=", 0), 0u) << differs.out;
  EXPECT_TRUE(fs::exists(dir_ / "diff.png"));

  const CommandRun json = apfield("compare " + golden + " " + other +
                                  " --json --tolerance 100 "
                                  "--max-diff-ratio 0.5 --max-diff-pixels 100000");
  EXPECT_EQ(json.exit_code, 0) << json.out;
  EXPECT_NE(json.out.find("\"verdict\": \"pass\""), std::string::npos) << json.out;

  const CommandRun missing = apfield("compare " + golden + " " + path("absent.png"));
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("absent.png: no such file"), std::string::npos) << missing.err;
  EXPECT_EQ(apfield("compare " + golden).exit_code, 2);
  EXPECT_EQ(apfield("compare " + golden + " " + golden + " --threshold 2").exit_code, 2);
}

TEST_F(Cli, ReportRendersTheFigureSet) {
  const CommandRun run =
      apfield("report --figures '" + testing::figures_dir().string() + "' --out " + path("report"));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("fig07_unicycle_beta20_trajectory: max_steps"), std::string::npos);
  EXPECT_TRUE(fs::exists(dir_ / "report" / "index.html"));
  EXPECT_TRUE(fs::exists(dir_ / "report" / "manifest.json"));
  EXPECT_TRUE(fs::exists(dir_ / "report" / "report.pdf"));
}

}  // namespace
}  // namespace apfield
