// End-to-end tests of `evoball replay` and `evoball report` (no browser: the page's content and
// the exit statuses; tests/cli/replay_browser_test.cc plays the page in headless Chromium).

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "cli_runner.h"

namespace evoball::cli {
namespace {

const char* kController = "docs/results/transfer-homing/controllers/homing-s1.sexpr";
const char* kConfig = "configs/ball_homing.yaml";

nlohmann::json PageData(const std::string& html) {
  const std::string open = "<script type=\"application/json\" id=\"evoball-replay-data\">";
  const std::size_t a = html.find(open);
  if (a == std::string::npos) return {};
  const std::size_t b = html.find("</script>", a);
  return nlohmann::json::parse(html.substr(a + open.size(), b - a - open.size()));
}

TEST(ReplayCliTest, EvalThenReplayBothFormats) {
  TempDir dir;
  RunResult r =
      RunEvoball({"eval", kController, "--config", kConfig, "--trials", "1", "--out", dir / "csv"},
                 dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = RunEvoball({"eval", kController, "--config", kConfig, "--trials", "1", "--format", "json",
                  "--out", dir / "json"},
                 dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = RunEvoball({"replay", dir / "csv/trajectory.csv", dir / "json/trajectory.json", "--html",
                  dir / "page.html", "--config", kConfig, "--label", "from csv", "--label",
                  "from json", "--still"},
                 dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("2 trajectories, 16 trials"), std::string::npos) << r.out;
  const nlohmann::json d = PageData(Slurp(dir / "page.html"));
  ASSERT_EQ(d["tracks"].size(), 2u);
  EXPECT_EQ(d["tracks"][0]["label"], "from csv");
  EXPECT_EQ(d["tracks"][0]["trials"].size(), 8u);
  // Same controller, config and seed: both files hold the same trials (CSV rounds to 1e-6 m).
  const auto& xa = d["tracks"][0]["trials"][3]["x"];
  const auto& xb = d["tracks"][1]["trials"][3]["x"];
  ASSERT_EQ(xa.size(), xb.size());
  ASSERT_GT(xa.size(), 5u);
  for (std::size_t i = 0; i < xa.size(); ++i)
    EXPECT_NEAR(xa[i].get<double>(), xb[i].get<double>(), 2e-5);
  if (r.err.find("no camera frames") == std::string::npos) {
    EXPECT_EQ(d["tracks"][0]["pixels"], 64);
    // base64 of 64 bytes per step
    EXPECT_EQ(d["tracks"][1]["trials"][3]["cam"].get<std::string>().size(),
              (xa.size() * 64 + 2) / 3 * 4);
  }
}

// The replay page draws the goal with the scene's stripe phase (the appearance file), as the
// camera renders it.
TEST(ReplayCliTest, GoalStripePhaseFollowsTheAppearance) {
  TempDir dir;
  RunResult r = RunEvoball(
      {"eval", kController, "--config", kConfig, "--trials", "1", "--out", dir / "e"}, dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::string appearance = Slurp(std::string(EVOBALL_SOURCE_DIR) + "/assets/appearance.yaml");
  const std::string key = "goal_starts_black: true";
  ASSERT_NE(appearance.find(key), std::string::npos);
  appearance.replace(appearance.find(key), key.size(), "goal_starts_black: false");
  { std::ofstream(dir / "blue_first.yaml") << appearance; }
  for (const bool black : {true, false}) {
    std::vector<std::string> args = {
        "replay",     dir / "e/trajectory.csv", "--html", dir / "page.html", "--config", kConfig,
        "--no-camera"};
    if (!black) args.insert(args.end(), {"--appearance", dir / "blue_first.yaml"});
    r = RunEvoball(args, dir.path());
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(PageData(Slurp(dir / "page.html"))["pitch"]["goal_starts_black"], black);
  }
}

TEST(ReplayCliTest, BadInputExitsTwoAndWritesNothing) {
  TempDir dir;
  std::string csv =
      "# evoball_trajectory_csv 0\n# task ball_homing backend lut controller c seed 1 steps 2 "
      "fitness 0\n";
  { std::ofstream(dir / "old.csv") << csv; }
  RunResult r = RunEvoball({"replay", dir / "old.csv", "--html", dir / "page.html"}, dir.path());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(dir / "old.csv"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("version"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "page.html"));
  r = RunEvoball({"replay", dir / "missing.csv", "--html", dir / "page.html"}, dir.path());
  EXPECT_EQ(r.exit_code, 2);
  r = RunEvoball(
      {"replay", dir / "old.csv", "--html", dir / "page.html", "--label", "a", "--label", "b"},
      dir.path());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--label"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "page.html"));
  std::filesystem::create_directory(dir / "empty");
  r = RunEvoball({"report", dir / "empty", "--html", dir / "report.html"}, dir.path());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(dir / "empty"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "report.html"));
}

TEST(ReplayCliTest, ReportOfARunAndOfAStudy) {
  TempDir dir;
  RunResult r =
      RunEvoball({"evolve", kConfig, "--seed", "2", "--set", "gp.generations=2", "--set",
                  "gp.population=8", "--set", "trials.repeats=1", "--out", dir / "run", "-q"},
                 dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = RunEvoball({"report", dir / "run", "--html", dir / "run.html", "--no-camera"}, dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("run report, 1 trajectories"), std::string::npos) << r.out;
  const std::string run = Slurp(dir / "run.html");
  EXPECT_NE(run.find("class=\"curve-best\""), std::string::npos);
  EXPECT_NE(run.find("best_trials.csv"), std::string::npos);
  EXPECT_EQ(PageData(run)["tracks"][0]["trials"].size(), 8u);

  // A shipped study folder (evoball study's outputs, no trajectories): its tables and plots.
  r = RunEvoball({"report", "docs/results/transfer-homing/study", "--html", dir / "study.html"},
                 dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("study report, 0 trajectories"), std::string::npos) << r.out;
  const std::string study = Slurp(dir / "study.html");
  EXPECT_NE(study.find("<h2>cells.csv</h2>"), std::string::npos);
  EXPECT_NE(study.find("<h2>trials.csv</h2>"), std::string::npos);
  EXPECT_NE(study.find("<h2>Dose-response and transfer plots</h2>"), std::string::npos);

  // A transfer folder with trajectories: the controller in both backends, the from side first.
  r = RunEvoball({"transfer", kController, "--config", kConfig, "--from", "lut", "--to", "bullet",
                  "--trials", "1", "--seed", "3", "--out", dir / "transfer"},
                 dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = RunEvoball({"report", dir / "transfer", "--html", dir / "transfer.html", "--no-camera"},
                 dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("study report, 2 trajectories"), std::string::npos) << r.out;
  const std::string transfer = Slurp(dir / "transfer.html");
  EXPECT_NE(transfer.find("<h2>controllers.csv</h2>"), std::string::npos);
  EXPECT_NE(transfer.find("Sim2Real correlation"), std::string::npos);
  const nlohmann::json d = PageData(transfer);
  ASSERT_EQ(d["tracks"].size(), 2u);
  EXPECT_EQ(d["tracks"][0]["backend"], "lut");
  EXPECT_EQ(d["tracks"][1]["backend"], "bullet");
  EXPECT_EQ(d["tracks"][1]["trials"].size(), 8u);
}

}  // namespace
}  // namespace evoball::cli
