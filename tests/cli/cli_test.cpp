#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "support/lab_fixtures.h"
#include "support/temporary_directory.h"
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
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

/// What a shell script (run with sh -c) prints on standard output.
std::string shell_output(const std::string& script) {
  std::string out;
  FILE* pipe = ::popen(script.c_str(), "r");
  if (pipe == nullptr) return out;
  std::array<char, 4096> buffer{};
  for (std::size_t n = 0; (n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0;) {
    out.append(buffer.data(), n);
  }
  ::pclose(pipe);
  return out;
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

TEST_F(Cli, HelpListsEverySubcommand) {
  const CommandRun help = apfield("--help");
  ASSERT_EQ(help.exit_code, 0);
  const std::string listed = help.out.substr(help.out.find("Subcommands:"));
  for (const char* name :
       {"simulate", "render", "animate", "report", "compare", "basin", "merge", "sweep"}) {
    EXPECT_NE(listed.find(std::string("\n  ") + name + " "), std::string::npos) << name;
  }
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

TEST_F(Cli, SimulateListsTheCriticalPointsOfU) {
  const CommandRun run = apfield("simulate " + figure("fig07_unicycle_beta20_trajectory") +
                                 " --json " + path("run.json"));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("  critical points of U:\n    minimum at (6.9397, 6.9397)"),
            std::string::npos)
      << run.out;
  EXPECT_NE(run.out.find("1.3289 m from the goal"), std::string::npos) << run.out;
  const std::string json = read_file(dir_ / "run.json");
  const std::size_t list = json.find("\"critical_points\": [");
  ASSERT_NE(list, std::string::npos) << json;
  EXPECT_NE(json.find("\"kind\": \"minimum\"", list), std::string::npos) << json;
  EXPECT_NE(json.find("\"kind\": \"saddle\"", list), std::string::npos) << json;
  EXPECT_NE(json.find("\"potential\": ", list), std::string::npos) << json;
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

TEST_F(Cli, ABadMapExitsWithTwoNamingTheMapAndWritesNothing) {
  std::ofstream(dir_ / "scene.yaml") << "map: {file: maps/room.yaml}\ngoal: [1, 1]\n"
                                        "robot: {model: integrator, start: {position: [2, 2]}}\n";
  const CommandRun missing = apfield("simulate " + path("scene.yaml") + " --csv " +
                                     path("out.csv") + " --json " + path("out.json"));
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("scene.yaml:1:13: map.file: cannot use the map: " +
                             (dir_ / "maps" / "room.yaml").string() + ": no such file"),
            std::string::npos)
      << missing.err;
  fs::create_directory(dir_ / "maps");
  std::ofstream(dir_ / "maps" / "room.yaml") << "image: room.pgm\nresolution: 0.05\n"
                                                "origin: [0, 0, 0]\nnegate: 0\n"
                                                "occupied_thresh: 0.65\nfree_thresh: 0.196\n";
  std::ofstream(dir_ / "maps" / "room.pgm") << "P5\n100000 100000\n255\n";
  const CommandRun huge = apfield("simulate " + path("scene.yaml") + " --csv " + path("out.csv"));
  EXPECT_EQ(huge.exit_code, 2);
  EXPECT_NE(huge.err.find("room.pgm: claims 100000 x 100000 pixels"), std::string::npos)
      << huge.err;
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

TEST_F(Cli, RenderRejectsAnUnknownFormat) {
  const CommandRun format = apfield("render " + figure("fig03_integrator_trajectory") + " --out " +
                                    path("") + " --format png,gif");
  EXPECT_EQ(format.exit_code, 2);
  EXPECT_NE(format.err.find("'gif' is not one of png, svg, pdf"), std::string::npos) << format.err;
  EXPECT_TRUE(dir_is_empty());
}

TEST_F(Cli, EveryCommandCreatesItsOutFolderAndItsParents) {
  const std::string trajectory = figure("fig03_integrator_trajectory");
  const std::vector<std::pair<std::string, std::string>> commands{
      {"render " + trajectory + " --format png", "fig03_integrator_trajectory.png"},
      {"animate " + trajectory + " --stride 30", "fig03_integrator_trajectory.gif"},
      {"sweep " + trajectory + " --set potential.repulsive.weight=1,2 --quiet --format png",
       "fig03_integrator_trajectory.png"},
      {"basin " + trajectory + " --grid 4 --quiet --format png", "fig03_integrator_trajectory.png"},
  };
  for (std::size_t i = 0; i < commands.size(); ++i) {
    const fs::path out = dir_ / ("made" + std::to_string(i)) / "by" / "the command";
    const auto& [arguments, written] = commands[i];
    const CommandRun run = apfield(arguments + " --out '" + out.string() + "'");
    ASSERT_EQ(run.exit_code, 0) << arguments << ": " << run.err;
    EXPECT_TRUE(fs::exists(out / written)) << arguments;
  }
}

TEST_F(Cli, AFailedCommandLeavesNoOutFolderAndAFileIsNoFolder) {
  const std::string bad = path("bad.yaml");
  std::ofstream(dir_ / "bad.yaml") << "robot: {kind: integrator}\nstart: [0, 0]\n";
  const std::string trajectory = figure("fig03_integrator_trajectory");
  for (const std::string& arguments :
       {"render " + bad, "animate " + bad, "sweep " + bad + " --set dt=1,2",
        "basin " + bad + " --grid 4", "render " + trajectory + " --format gif"}) {
    const CommandRun run = apfield(arguments + " --out " + path("never/made"));
    EXPECT_EQ(run.exit_code, 2) << arguments;
    EXPECT_FALSE(fs::exists(dir_ / "never")) << arguments;
  }
  std::ofstream(dir_ / "a file") << "not a folder";
  fs::create_directory(dir_ / "figures");
  fs::copy_file(testing::figures_dir() / "fig03_integrator_trajectory.yaml",
                dir_ / "figures" / "fig03_integrator_trajectory.yaml");
  for (const std::string& command :
       {"render " + trajectory, "animate " + trajectory, "basin " + trajectory + " --grid 4",
        "report --figures " + path("figures")}) {
    const CommandRun run = apfield(command + " --out " + path("a file"));
    EXPECT_EQ(run.exit_code, 1) << command;
    EXPECT_NE(run.err.find("--out: '" + (dir_ / "a file").string() + "' is not a directory"),
              std::string::npos)
        << command << run.err;
  }
}

TEST_F(Cli, RenderDrawsInTheStyleAskedFor) {
  const CommandRun run = apfield("render " + figure("fig03_integrator_trajectory") + " --out " +
                                 path("") + " --style paper");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const std::string png = testing::read_file(dir_ / "fig03_integrator_trajectory.png");
  ASSERT_GT(png.size(), 24u);
  // 3.5 in at 300 dpi: 1050 px, big-endian at byte 16 of the header.
  EXPECT_EQ(static_cast<unsigned char>(png[18]) << 8 | static_cast<unsigned char>(png[19]), 1050);
  const CommandRun unknown = apfield("render " + figure("fig03_integrator_trajectory") + " --out " +
                                     path("") + " --style poster");
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_NE(unknown.err.find("'poster' is not one of screen, paper, slides"), std::string::npos)
      << unknown.err;
  const CommandRun paper = apfield("report --out " + path("r") + " --paper a5");
  EXPECT_EQ(paper.exit_code, 2);
  EXPECT_FALSE(fs::exists(dir_ / "r"));
}

TEST_F(Cli, AnimateWritesAGifAndAWebpTheSameEveryTime) {
  const std::string arguments = "animate " + figure("fig03_integrator_trajectory") +
                                " --format gif,webp --size 300 --fps 10 --out ";
  const CommandRun run = apfield(arguments + path(""));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("fig03_integrator_trajectory.gif ("), std::string::npos) << run.out;
  const std::string gif = read_file(dir_ / "fig03_integrator_trajectory.gif");
  EXPECT_EQ(gif.substr(0, 6), "GIF89a");
  // Logical screen width and height, little-endian: 300 x 300 px, the figure's shape.
  EXPECT_EQ(static_cast<unsigned char>(gif[6]) | static_cast<unsigned char>(gif[7]) << 8, 300);
  EXPECT_EQ(static_cast<unsigned char>(gif[8]) | static_cast<unsigned char>(gif[9]) << 8, 300);
  const std::string webp = read_file(dir_ / "fig03_integrator_trajectory.webp");
  EXPECT_EQ(webp.substr(0, 4), "RIFF");
  EXPECT_EQ(webp.substr(8, 4), "WEBP");
  fs::create_directory(dir_ / "again");
  ASSERT_EQ(apfield(arguments + path("again")).exit_code, 0);
  EXPECT_EQ(read_file(dir_ / "again" / "fig03_integrator_trajectory.gif"), gif);
  EXPECT_EQ(read_file(dir_ / "again" / "fig03_integrator_trajectory.webp"), webp);
}

TEST_F(Cli, AnimateRefusesWhatItCannotAnimateAndWritesNothing) {
  const std::string trajectory = figure("fig05_unicycle_trajectory");
  const std::vector<std::pair<std::string, std::string>> bad{
      {"animate " + figure("basin_two_discs_unicycle"), "a basin map has no single run"},
      {"animate " + figure("sweep_q3_4_beta_ratio"), "a sweep has no single run"},
      {"animate " + figure("surface_two_discs"), "a surface figure is not animated"},
      {"animate " + figure("fig01_integrator_field_initial"), "does not show the path"},
      {"animate " + trajectory + " --format gif,apng", "'apng' is not an animation format"},
      {"animate " + trajectory + " --size 20", "from 100 to 4000"},
      {"animate " + trajectory + " --size 600x", "the height '' is not"},
      {"animate " + trajectory + " --fps 0", "--fps"},
      {"animate " + trajectory + " --fps 100", "--fps"},
      {"animate " + trajectory + " --duration 5 --stride 2", "excludes"},
      {"animate " + trajectory + " --stride 1 --fps 1 --hold 601", "--hold"},
  };
  for (const auto& [arguments, words] : bad) {
    const CommandRun run = apfield(arguments + " --out " + path(""));
    EXPECT_EQ(run.exit_code, 2) << arguments;
    EXPECT_NE(run.err.find(words), std::string::npos) << arguments << ": " << run.err;
  }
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

/// Baseline and results folders for `compare`, made of the committed goldens: fig05 on both
/// sides in a subfolder and, with add_failures(), fig04 over fig05 (changed), one only in the
/// baseline, one only in the results, and one corrupt result.
class CliFolders : public Cli {
 protected:
  void SetUp() override {
    Cli::SetUp();
    put("baseline/plots/same.png", "fig05_unicycle_trajectory");
    put("results/plots/same.png", "fig05_unicycle_trajectory");
  }
  void put(const std::string& relative, const std::string& golden) const {
    fs::create_directories((dir_ / relative).parent_path());
    fs::copy_file(fs::path(APFIELD_SNAPSHOTS_DIR) / (golden + ".png"), dir_ / relative,
                  fs::copy_options::overwrite_existing);
  }
  void add_failures() const {
    put("baseline/changed.png", "fig05_unicycle_trajectory");
    put("results/changed.png", "fig04_unicycle_initial_pose");
    put("baseline/gone.png", "fig05_unicycle_trajectory");
    put("results/new.png", "fig05_unicycle_trajectory");
    put("baseline/corrupt.png", "fig05_unicycle_trajectory");
    std::ofstream(dir_ / "results/corrupt.png") << "not a PNG";
  }
  CommandRun compare(const std::string& options = "") const {
    return apfield("compare " + path("baseline") + " " + path("results") + " " + options);
  }
};

TEST_F(CliFolders, CompareOfPassingFoldersExitsZero) {
  const CommandRun run = compare();
  EXPECT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(run.out,
            "plots/same.png: PASS rms=0.000 (tol 0), 0 px (0.00%) differ (max 0)\n"
            "1 image: 1 passed, 0 failed (0 changed, 0 missing, 0 new, 0 unreadable)\n");
}

TEST_F(CliFolders, CompareOfFailingFoldersExitsOneAndSaysWhy) {
  add_failures();
  const CommandRun run = compare("--tolerance 0.5");
  EXPECT_EQ(run.exit_code, 1) << run.err;
  EXPECT_EQ(run.err, "");
  std::istringstream lines(run.out);
  std::vector<std::string> starts;
  for (std::string line; std::getline(lines, line);) starts.push_back(line.substr(0, 20));
  EXPECT_EQ(starts, (std::vector<std::string>{"changed.png: FAIL rm", "corrupt.png: ERROR /",
                                              "gone.png: MISSING on", "new.png: NEW only in",
                                              "plots/same.png: PASS", "5 images: 1 passed, "}))
      << run.out;
  EXPECT_NE(run.out.find("4 failed (1 changed, 1 missing, 1 new, 1 unreadable)"),
            std::string::npos);
  EXPECT_NE(run.out.find("rms=0.000 (tol 0.5)"), std::string::npos) << run.out;
}

TEST_F(CliFolders, CompareWritesTheReportAndJunit) {
  add_failures();
  const CommandRun run =
      compare("--report " + path("report") + " --junit " + path("junit.xml") + " --json");
  EXPECT_EQ(run.exit_code, 1) << run.err;
  const auto json = nlohmann::json::parse(run.out);
  EXPECT_EQ(json["totals"]["failed"], 4);
  EXPECT_EQ(read_file(dir_ / "report/summary.json"), run.out);
  const std::string html = read_file(dir_ / "report/index.html");
  EXPECT_EQ(html.find("<script"), std::string::npos);
  EXPECT_TRUE(fs::exists(dir_ / "report/images/changed.png/diff.png"));
  EXPECT_TRUE(fs::exists(dir_ / "report/summary.md"));
  const std::string junit = read_file(dir_ / "junit.xml");
  EXPECT_NE(junit.find("tests=\"5\" failures=\"4\""), std::string::npos) << junit;
  EXPECT_EQ(shell_output("xmllint --xpath 'count(//testcase)' " + path("junit.xml")), "5\n");
  EXPECT_EQ(shell_output("xmllint --xpath 'count(//testcase/failure)' " + path("junit.xml")),
            "4\n");

  // The report inside the results folder is no image of the results when compared again.
  const CommandRun again = apfield("compare " + path("baseline") + " " + path("results") +
                                   " --report " + path("results/report"));
  EXPECT_EQ(again.exit_code, 1);
  const CommandRun inside = apfield("compare " + path("baseline") + " " + path("results") +
                                    " --report " + path("results/report"));
  EXPECT_EQ(inside.out, again.out);
  EXPECT_EQ(inside.out.find("report/"), std::string::npos) << inside.out;
}

TEST_F(CliFolders, UpdateCopiesOverBaselinesAndKeepsMissingOnes) {
  add_failures();
  const CommandRun run = compare("--update");
  EXPECT_EQ(run.exit_code, 1) << "gone.png is still missing, corrupt.png refused: " << run.out;
  EXPECT_NE(run.out.find("\nupdated changed.png\n"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("\nadded new.png\n"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("\nkept gone.png: only in the baseline, not deleted\n"),
            std::string::npos);
  EXPECT_NE(run.out.find("\nrefused corrupt.png: "), std::string::npos);
  EXPECT_TRUE(fs::exists(dir_ / "baseline/gone.png"));
  EXPECT_EQ(read_file(dir_ / "baseline/new.png"), read_file(dir_ / "results/new.png"));

  fs::remove(dir_ / "baseline/gone.png");
  fs::remove(dir_ / "baseline/corrupt.png");
  fs::remove(dir_ / "results/corrupt.png");
  put("results/changed.png", "fig10_unicycle_two_discs_trajectory");
  const CommandRun clean = compare("--update");
  EXPECT_EQ(clean.exit_code, 0) << clean.out;
  EXPECT_NE(clean.out.find("\nupdated changed.png\n"), std::string::npos) << clean.out;
  EXPECT_EQ(compare().exit_code, 0);
}

TEST_F(CliFolders, CompareRefusesWrongArgumentsWithTwo) {
  const CommandRun mixed =
      apfield("compare " + path("baseline") + " " + path("results/plots/same.png"));
  EXPECT_EQ(mixed.exit_code, 2);
  EXPECT_NE(mixed.err.find("is a folder but"), std::string::npos) << mixed.err;
  EXPECT_EQ(apfield("compare " + path("baseline") + " " + path("absent")).exit_code, 2);
  EXPECT_EQ(compare("--diff " + path("d.png")).exit_code, 2);
  const std::string png = path("results/plots/same.png");
  EXPECT_EQ(apfield("compare " + png + " " + png + " --update").exit_code, 2);
  EXPECT_EQ(apfield("compare " + png + " " + png + " --report " + path("r")).exit_code, 2);
  const CommandRun not_a_report = compare("--report " + path("baseline"));
  EXPECT_EQ(not_a_report.exit_code, 2);
  EXPECT_NE(not_a_report.err.find("--report needs"), std::string::npos) << not_a_report.err;
}

TEST_F(Cli, ReportRendersTheFigureSet) {
  const CommandRun run =
      apfield("report --figures '" + testing::figure_set_dir(dir_ / "figures").string() +
              "' --out " + path("report"));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("fig05_unicycle_trajectory: max_steps"), std::string::npos) << run.out;
  EXPECT_TRUE(fs::exists(dir_ / "report" / "index.html"));
  EXPECT_TRUE(fs::exists(dir_ / "report" / "manifest.json"));
  EXPECT_TRUE(fs::exists(dir_ / "report" / "report.pdf"));
}

TEST_F(Cli, BasinWritesTheMapAndOneCsvRowPerStart) {
  const CommandRun run = apfield("basin " + figure("fig10_unicycle_two_discs_trajectory") +
                                 " --grid 20 --format png,svg --quiet --out " + path("") +
                                 " --csv " + path("map.csv"));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_TRUE(run.err.empty()) << run.err;
  EXPECT_NE(run.out.find("Of 400 starts: reached"), std::string::npos) << run.out;
  EXPECT_TRUE(fs::exists(dir_ / "fig10_unicycle_two_discs_trajectory.png"));
  EXPECT_TRUE(fs::exists(dir_ / "fig10_unicycle_two_discs_trajectory.svg"));
  std::istringstream csv(read_file(dir_ / "map.csv"));
  std::vector<std::string> lines;
  for (std::string line; std::getline(csv, line);) lines.push_back(line);
  ASSERT_EQ(lines.size(), 401u);
  EXPECT_EQ(lines[0].rfind("x,y,outcome,outcome_time,steps,", 0), 0u);
  EXPECT_EQ(lines[1].rfind("0.25,0.25,", 0), 0u) << lines[1];
  EXPECT_EQ(lines[22].rfind("0.75,0.75,", 0), 0u) << lines[22];
}

TEST_F(Cli, MergedShardsAreTheUnshardedMapByteForByte) {
  const std::string scenario = figure("fig10_unicycle_two_discs_trajectory");
  fs::create_directories(dir_ / "whole");
  fs::create_directories(dir_ / "merged");
  ASSERT_EQ(apfield("basin " + scenario + " --grid 30 --quiet --format png --out " + path("whole") +
                    " --csv " + path("whole/map.csv"))
                .exit_code,
            0);
  for (const char* shard : {"1/3", "2/3", "3/3"}) {
    const std::string name = std::string("shard") + shard[0] + ".csv";
    const CommandRun run = apfield("basin " + scenario + " --grid 30 --quiet --shard " + shard +
                                   " --csv " + path(name));
    ASSERT_EQ(run.exit_code, 0) << run.err;
    EXPECT_TRUE(fs::exists(dir_ / (name + ".meta.json"))) << name;
  }
  const CommandRun merged =
      apfield("merge " + scenario + " " + path("shard3.csv") + " " + path("shard1.csv") + " " +
              path("shard2.csv") + " --format png --out " + path("merged") + " --csv " +
              path("merged/map.csv"));
  ASSERT_EQ(merged.exit_code, 0) << merged.err;
  EXPECT_EQ(read_file(dir_ / "merged" / "map.csv"), read_file(dir_ / "whole" / "map.csv"));
  const std::string png = "fig10_unicycle_two_discs_trajectory.png";
  EXPECT_EQ(read_file(dir_ / "merged" / png), read_file(dir_ / "whole" / png));

  const CommandRun missing = apfield("merge " + scenario + " " + path("shard1.csv") + " " +
                                     path("shard2.csv") + " --out " + path("merged"));
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("shard 3 of 3 is missing"), std::string::npos) << missing.err;
  const CommandRun other =
      apfield("merge " + figure("fig03_integrator_trajectory") + " " + path("shard1.csv") + " " +
              path("shard2.csv") + " " + path("shard3.csv") + " --out " + path("merged"));
  EXPECT_EQ(other.exit_code, 2);
  EXPECT_NE(other.err.find("another scenario"), std::string::npos) << other.err;

  // An outcome edited in place, the file as long as before: only the CRC-32 tells.
  std::string edited = read_file(dir_ / "shard2.csv");
  const std::size_t at = edited.find(",reached,");
  ASSERT_NE(at, std::string::npos);
  edited.replace(at, 9, ",stalled,");
  std::ofstream(dir_ / "shard2.csv", std::ios::binary) << edited;
  fs::remove(dir_ / "merged" / "map.csv");
  const CommandRun changed =
      apfield("merge " + scenario + " " + path("shard1.csv") + " " + path("shard2.csv") + " " +
              path("shard3.csv") + " --out " + path("merged") + " --csv " + path("merged/map.csv"));
  EXPECT_EQ(changed.exit_code, 2);
  EXPECT_NE(changed.err.find("shard2.csv was changed since apfield wrote it"), std::string::npos)
      << changed.err;
  EXPECT_FALSE(fs::exists(dir_ / "merged" / "map.csv"));
}

TEST_F(Cli, BasinRejectsBadOptionsWithoutWriting) {
  const std::string scenario = figure("fig10_unicycle_two_discs_trajectory");
  EXPECT_EQ(apfield("basin " + scenario + " --out " + path("")).exit_code, 2);  // no grid
  EXPECT_EQ(apfield("basin " + scenario + " --grid 1 --out " + path("")).exit_code, 2);
  EXPECT_EQ(
      apfield("basin " + scenario + " --grid 10 --shard 0/2 --csv " + path("a.csv")).exit_code, 2);
  EXPECT_EQ(apfield("basin " + scenario + " --grid 10 --shard 1/2").exit_code, 2);  // no csv
  EXPECT_EQ(apfield("basin " + figure("fig03_integrator_trajectory") + " --grid 10 --heading 1 " +
                    "--out " + path(""))
                .exit_code,
            2);
  EXPECT_TRUE(dir_is_empty());
}

TEST_F(Cli, SweepWritesItsFigureAndOneRowPerRun) {
  const CommandRun run =
      apfield("sweep " + figure("fig03_integrator_trajectory") +
              " --set potential.repulsive.weight=1,20 --set 'obstacles[0].center=[3,3]:[4,4]:3'" +
              " --metric final_distance --quiet --format png --out " + path("") + " --csv " +
              path("sweep.csv"));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("6 runs:"), std::string::npos) << run.out;
  const std::string csv = read_file(dir_ / "sweep.csv");
  EXPECT_EQ(csv.rfind("potential.repulsive.weight,obstacles[0].center,outcome,", 0), 0u) << csv;
  EXPECT_NE(csv.find("\n20,\"[3.5, 3.5]\","), std::string::npos) << csv;
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 7);
  EXPECT_TRUE(fs::exists(dir_ / "fig03_integrator_trajectory.png"));
}

TEST_F(Cli, SweepErrorsNameTheSetAndWriteNothing) {
  const CommandRun unknown = apfield("sweep " + figure("fig03_integrator_trajectory") +
                                     " --set potential.repulsive.wieght=1,2 --out " + path(""));
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_NE(unknown.err.find("--set potential.repulsive.wieght=1,2"), std::string::npos)
      << unknown.err;
  const CommandRun nothing =
      apfield("sweep " + figure("fig03_integrator_trajectory") + " --out " + path(""));
  EXPECT_EQ(nothing.exit_code, 2);
  EXPECT_NE(nothing.err.find("nothing to sweep"), std::string::npos);
  EXPECT_TRUE(dir_is_empty());
}

/// Ctrl-C during a long map: the batch stops at its next block, says so, exits with 130 and
/// writes nothing. (A signal that came before apfield set its handler would also end in 130, from
/// the shell, but without the message.)
TEST_F(Cli, InterruptedBasinExitsWith130AndWritesNothing) {
  const std::string command = std::string("'") + APFIELD_EXECUTABLE + "' basin " +
                              figure("fig10_unicycle_two_discs_trajectory") +
                              " --grid 1500 --quiet --out " + path("") + " --csv " +
                              path("map.csv") + " 2>&1";
  const std::string script =
      command + " & pid=$!; sleep 1; kill -INT $pid; wait $pid; echo \"exit $?\"";
  const std::string out = shell_output(script);
  EXPECT_EQ(out, "apfield: interrupted: nothing was written\nexit 130\n");
  EXPECT_TRUE(dir_is_empty());
}

/// Ctrl-C during a long animation: it stops at its next frame, exits with 130 and writes nothing.
TEST_F(Cli, InterruptedAnimationExitsWith130AndWritesNothing) {
  // 300 lossless WebP frames of 3000 x 3000 px take half a minute: Ctrl-C comes in the middle.
  // (The GIF draws and encodes only the rows that change, and is done in well under a second.)
  const std::string command =
      std::string("'") + APFIELD_EXECUTABLE + "' animate " + figure("fig05_unicycle_trajectory") +
      " --stride 1 --fps 50 --size 3000 --format webp --quiet --out " + path("") + " 2>&1";
  const std::string script =
      command + " & pid=$!; sleep 1; kill -INT $pid; wait $pid; echo \"exit $?\"";
  EXPECT_EQ(shell_output(script), "apfield: interrupted: nothing was written\nexit 130\n");
  EXPECT_TRUE(dir_is_empty());
}

/// A full disk, as a file size limit: the write fails, apfield says so, exits with 1 and leaves no
/// file, not even a temporary one (the kernel's SIGXFSZ would kill it mid-write).
TEST_F(Cli, AFullDiskLeavesNoFileBehind) {
  const std::string script = "ulimit -f 20; '" + std::string(APFIELD_EXECUTABLE) + "' render " +
                             figure("fig03_integrator_trajectory") +
                             " --format png,svg,pdf --out " + path("") + " 2>&1; echo \"exit $?\"";
  const std::string out = shell_output(script);
  EXPECT_NE(out.find("write failed: File too large"), std::string::npos) << out;
  EXPECT_NE(out.find("exit 1\n"), std::string::npos) << out;
  EXPECT_TRUE(dir_is_empty());
}

}  // namespace
}  // namespace apfield
