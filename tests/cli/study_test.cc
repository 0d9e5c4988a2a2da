// End-to-end tests of `evoball study`: a small study runs and writes the documented columns,
// --threads 1 and 2 give the same bytes, a study killed with SIGKILL and resumed gives the same
// trials.csv and summary.json, bad study files are file:line:key errors.

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "app/run_session.h"
#include "cli/cli_runner.h"
#include "core/hash.h"
#include "core/rng.h"
#include "io/study_file.h"
#include "tasks/robot_experiment.h"

namespace evoball::cli {
namespace {

constexpr const char* kControllers = "docs/results/transfer-homing-live/controllers/homing-s";

class StudyTest : public ::testing::Test {
 protected:
  std::string Write(const std::string& name, const std::string& text) {
    const std::string path = dir_ / name;
    std::ofstream(path) << text;
    return path;
  }
  // a small homing study: n controllers, sim (lut) against a second condition.
  std::string SmallStudy(int controllers, const std::string& other_backend, int steps,
                         const std::string& extra = "") {
    std::string s = "config: configs/ball_homing.yaml\ncontrollers:\n";
    for (int i = 1; i <= controllers; ++i)
      s += "  - " + std::string(kControllers) + std::to_string(i) + ".sexpr\n";
    s += "conditions:\n  sim: {backend: lut, set: {trials.steps: " + std::to_string(steps) +
         "}}\n  reality: {backend: " + other_backend +
         ", set: {trials.steps: " + std::to_string(steps) + "}}\n";
    s += "trials: {repeats: 2, seed: 11}\nmetrics: [fitness, success, steps_to_ball]\n";
    s += "bootstrap: 200\n" + extra;
    return s;
  }
  RunResult Study(const std::string& file, const std::string& out, int threads) {
    return RunEvoball({"study", file, "--out", out, "--threads", std::to_string(threads)},
                      captures_.path());
  }
  TempDir dir_, captures_;
};

std::string FirstLine(const std::string& text) { return text.substr(0, text.find('\n')); }

TEST_F(StudyTest, RunsAndWritesTheDocumentedColumns) {
  const std::string file =
      Write("s.yaml", SmallStudy(3, "lut", 60,
                                 "factors:\n  - {key: lut.ir_noise, values: [true, false], "
                                 "conditions: [reality]}\n"));
  const RunResult r = Study(file, dir_ / "out", 1);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string trials = Slurp(dir_ / "out/trials.csv");
  EXPECT_EQ(FirstLine(trials),
            "cell,controller,condition,backend,lut.ir_noise,trial,start,repeat,seed,fitness,"
            "success,steps_to_ball");
  // 3 controllers x (1 sim level + 2 reality levels) x 8 starts x 2 repeats
  EXPECT_EQ(std::count(trials.begin(), trials.end(), '\n'), 1 + 3 * 3 * 16);
  const std::string cells = Slurp(dir_ / "out/cells.csv");
  EXPECT_EQ(FirstLine(cells),
            "cell,controller,condition,backend,lut.ir_noise,trials,fitness_n,fitness_mean,"
            "fitness_sd,fitness_ci_lo,fitness_ci_hi,success_n,success_mean,success_sd,"
            "success_ci_lo,success_ci_hi,steps_to_ball_n,steps_to_ball_mean,steps_to_ball_sd,"
            "steps_to_ball_ci_lo,steps_to_ball_ci_hi");
  EXPECT_EQ(std::count(cells.begin(), cells.end(), '\n'), 1 + 9);
  const auto j = nlohmann::json::parse(Slurp(dir_ / "out/summary.json"));
  ASSERT_EQ(j["comparisons"].size(), 2u) << "reality at each ir_noise level against sim";
  const auto& fit = j["comparisons"][0]["metrics"]["fitness"];
  ASSERT_EQ(fit["controllers"].size(), 3u);
  for (const auto& c : fit["controllers"]) {
    EXPECT_TRUE(c.contains("welch_p_holm"));
    EXPECT_TRUE(c.contains("mann_whitney_p_holm"));
    EXPECT_TRUE(c.contains("hedges_g_ci_lo"));
    if (!c["welch_p"].is_null() && !c["welch_p_holm"].is_null()) {
      EXPECT_GE(c["welch_p_holm"].get<double>(), c["welch_p"].get<double>());
    }
  }
  EXPECT_EQ(fit["transferability_rank_correlation"]["n"], 3);
  EXPECT_NE(j["seed_derivation"].get<std::string>().find("DeriveSeed"), std::string::npos);
  EXPECT_FALSE(j["resolved_configs"][0]["files"].empty()) << "table hashes";
  // every condition level names the files it read, by role, with the hash of their bytes
  const std::string md = Slurp(dir_ / "out/summary.md");
  EXPECT_NE(md.find("## Files each condition level read"), std::string::npos) << md;
  for (const auto& level : j["resolved_configs"]) {
    std::vector<std::string> roles;
    for (const auto& f : level["files"]) {
      roles.push_back(f["role"].get<std::string>());
      EXPECT_EQ(f["fnv1a64"].get<std::string>(), HashHex(Slurp(f["path"].get<std::string>())));
      EXPECT_NE(md.find("| `" + roles.back() + "` | `" + f["path"].get<std::string>() + "` | `" +
                        f["fnv1a64"].get<std::string>() + "` |"),
                std::string::npos)
          << md;
    }
    for (const char* role : {"tables.ir_wall", "tables.odometry", "sensor_tables.goal_detector"})
      EXPECT_NE(std::find(roles.begin(), roles.end(), role), roles.end()) << role;
  }
  for (const auto& c : j["cells"]) {
    const auto& m = c["metrics"]["fitness"];
    EXPECT_LE(m["ci_lo"].get<double>(), m["mean"].get<double>());
    EXPECT_GE(m["ci_hi"].get<double>(), m["mean"].get<double>());
  }
  EXPECT_NE(Slurp(dir_ / "out/summary.md").find("Transferability rank correlation"),
            std::string::npos);
  EXPECT_NE(r.err.find("9/9 cells"), std::string::npos) << r.err;
}

TEST_F(StudyTest, TurnRateAndGoalMissMetricsAreWrittenPerTrial) {
  std::string text = SmallStudy(2, "lut", 60);
  const std::string old_metrics = "metrics: [fitness, success, steps_to_ball]";
  text.replace(text.find(old_metrics), old_metrics.size(),
               "metrics: [turn_rate_dps, goal_miss_turning]");
  const RunResult r = Study(Write("m.yaml", text), dir_ / "out", 1);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::istringstream trials(Slurp(dir_ / "out/trials.csv"));
  std::string line;
  std::getline(trials, line);
  EXPECT_EQ(line,
            "cell,controller,condition,backend,trial,start,repeat,seed,turn_rate_dps,"
            "goal_miss_turning");
  int rows = 0, turning = 0, misses_defined = 0;
  while (std::getline(trials, line)) {
    ++rows;
    const std::string miss = line.substr(line.rfind(',') + 1);
    const std::string head = line.substr(0, line.rfind(','));
    const double turn = std::stod(head.substr(head.rfind(',') + 1));
    EXPECT_GE(turn, 0.0) << line;
    EXPECT_LT(turn, 400.0) << line;  // the Khepera turns at most about 170 degrees/s
    if (turn > 1.0) ++turning;
    if (miss != "nan") {
      ++misses_defined;
      EXPECT_GE(std::stod(miss), 0.0) << line;
      EXPECT_LE(std::stod(miss), 1.0) << line;
    }
  }
  EXPECT_EQ(rows, 2 * 2 * 16);
  EXPECT_GT(turning, rows / 2) << "homing controllers turn towards the ball";
  EXPECT_GT(misses_defined, 0) << "some homing trials turn with the goal in view";
}

TEST_F(StudyTest, ThreadCountDoesNotChangeTheBytes) {
  const std::string file =
      Write("s.yaml",
            SmallStudy(4, "lut", 60, "factors:\n  - {key: lut.ir_noise, values: [true, false]}\n"));
  ASSERT_EQ(Study(file, dir_ / "one", 1).exit_code, 0);
  ASSERT_EQ(Study(file, dir_ / "two", 2).exit_code, 0);
  for (const char* f : {"trials.csv", "cells.csv", "summary.json", "summary.md"}) {
    EXPECT_FALSE(Slurp(dir_ / "one/" + f).empty()) << f;
    EXPECT_EQ(Slurp(dir_ / "one/" + f), Slurp(dir_ / "two/" + f)) << f;
  }
}

TEST_F(StudyTest, KilledAndResumedGivesTheSameBytes) {
  const std::string file = Write("s.yaml", SmallStudy(4, "bullet", 200));
  const std::string reference = dir_ / "reference", killed = dir_ / "killed";
  ASSERT_EQ(Study(file, reference, 2).exit_code, 0);
  int cells_before = 0;
  {
    Child child({"study", file, "--out", killed, "--threads", "1"}, captures_ / "killed");
    ASSERT_TRUE(child.started());
    // bounded poll: wait for the first finished bullet cell (cells 1, 3, ... are bullet ones).
    for (int i = 0; i < 600000 && !child.Exited(); ++i) {
      if (std::filesystem::exists(killed + "/cells/00001.csv")) break;
      std::this_thread::sleep_for(std::chrono::microseconds(100));
    }
    ASSERT_FALSE(child.Exited()) << "the study ended before it could be killed";
    child.Kill(SIGKILL);
    EXPECT_EQ(child.ExitCode(), 128 + SIGKILL);
  }
  for (const auto& e : std::filesystem::directory_iterator(killed + "/cells"))
    cells_before += e.path().extension() == ".csv";
  EXPECT_GE(cells_before, 2);
  EXPECT_LT(cells_before, 8) << "killed mid-way";
  EXPECT_FALSE(std::filesystem::exists(killed + "/trials.csv"));
  const RunResult again = Study(file, killed, 1);
  EXPECT_NE(again.exit_code, 0) << "a non-empty --out needs --resume";
  const RunResult resumed =
      RunEvoball({"study", file, "--out", killed, "--threads", "2", "--resume"}, captures_.path());
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_EQ(Slurp(killed + "/trials.csv"), Slurp(reference + "/trials.csv"));
  EXPECT_EQ(Slurp(killed + "/summary.json"), Slurp(reference + "/summary.json"));
}

// collects column `name` of a CSV text.
std::vector<std::string> Column(const std::string& csv, const std::string& name) {
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  auto split = [](const std::string& l) {
    std::vector<std::string> f;
    std::stringstream ss(l);
    for (std::string x; std::getline(ss, x, ',');) f.push_back(x);
    return f;
  };
  const std::vector<std::string> header = split(line);
  const auto at = std::find(header.begin(), header.end(), name) - header.begin();
  std::vector<std::string> out;
  while (std::getline(in, line)) out.push_back(split(line).at(static_cast<std::size_t>(at)));
  return out;
}

TEST_F(StudyTest, EvolveBlocksRunInsideTheStudyAndTheirSeedsStayHeldOut) {
  constexpr int kPopulation = 8, kGenerations = 2;
  const std::string file =
      Write("s.yaml", SmallStudy(1, "lut", 60,
                                 "evolve:\n  - {name: small, config: configs/ball_homing.yaml, "
                                 "seeds: [3, 4], set: {gp.population: " +
                                     std::to_string(kPopulation) +
                                     ", gp.generations: " + std::to_string(kGenerations) +
                                     ", trials.steps: 60, trials.repeats: 1}}\n"));
  const std::string out = dir_ / "out";
  const RunResult r = Study(file, out, 2);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* run : {"s3", "s4"}) {
    const std::string folder = out + "/runs/small/" + run;
    EXPECT_TRUE(std::filesystem::exists(folder + "/best.sexpr")) << folder;
    EXPECT_NE(Slurp(folder + "/provenance.json").find("\"finished\""), std::string::npos);
  }
  const std::string trials = Slurp(out + "/trials.csv");
  const std::vector<std::string> controllers = Column(trials, "controller");
  // 3 controllers (one file, two evolved) x 2 conditions x 8 starts x 2 repeats
  ASSERT_EQ(controllers.size(), 3u * 2 * 16);
  EXPECT_EQ(std::count(controllers.begin(), controllers.end(), "runs/small/s3/best.sexpr"), 32);
  EXPECT_EQ(std::count(controllers.begin(), controllers.end(), "runs/small/s4/best.sexpr"), 32);
  const auto j = nlohmann::json::parse(Slurp(out + "/summary.json"));
  EXPECT_EQ(j["evolve"][0]["folders"][1], "runs/small/s4");
  EXPECT_NE(j["seed_derivation"].get<std::string>().find("small:3,4"), std::string::npos);

  // no study trial seed is an evolution, selection or held-out trial seed of the runs (a
  // generous superset of the seed tuples the runs can draw).
  std::set<std::uint64_t> run_seeds;
  for (std::uint64_t run : {3, 4}) {
    const std::uint64_t held_out = DeriveSeed(run, {app::kHeldOutKey});
    for (std::uint64_t t = 0; t < 128; ++t) {
      run_seeds.insert(DeriveSeed(held_out, {0, 0, t}));
      for (std::uint64_t i = 0; i < 256; ++i) {
        run_seeds.insert(DeriveSeed(run, {tasks::RobotExperiment::kSelectionGeneration, i, t}));
        for (std::uint64_t g = 0; g <= 4 * kGenerations; ++g)
          run_seeds.insert(DeriveSeed(run, {g, i, t}));
      }
    }
  }
  const std::vector<std::string> seeds = Column(trials, "seed");
  const std::uint64_t e = DeriveSeed(11, {io::kStudySeedKey});
  for (std::size_t row = 0; row < seeds.size(); ++row) {
    const std::uint64_t seed = std::stoull(seeds[row]);
    EXPECT_EQ(run_seeds.count(seed), 0u) << "row " << row;
    EXPECT_EQ(seed, DeriveSeed(e, {0, 0, std::stoull(Column(trials, "trial")[row])}));
  }

  // --resume on a finished study keeps the runs (skipped) and gives the same bytes.
  const std::string stats = Slurp(out + "/runs/small/s3/stats.csv");
  const RunResult again = RunEvoball({"study", file, "--out", out, "--resume"}, captures_.path());
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_NE(again.err.find("skipped"), std::string::npos) << again.err;
  EXPECT_EQ(Slurp(out + "/runs/small/s3/stats.csv"), stats);
  EXPECT_EQ(Slurp(out + "/trials.csv"), trials);
}

struct BadStudy {
  const char* name;
  const char* text;
  const char* expect;  // in the message: file:line and key
};

TEST_F(StudyTest, BadStudyFilesAreFileLineKeyErrorsBeforeAnythingRuns) {
  const std::string head =
      "config: configs/ball_homing.yaml\ncontrollers: [docs/results/transfer-homing-live/"
      "controllers/homing-s1.sexpr]\n";
  const BadStudy cases[] = {
      {"unknown", "conditions:\n  sim: {backend: lut}\ntrails: {repeats: 2}\n", ":5: key 'trails'"},
      {"duplicate", "conditions:\n  sim: {backend: lut}\n  sim: {backend: bullet}\n",
       "key 'conditions.sim'"},
      {"backend", "conditions:\n  sim: {backend: ode}\n", ":4: key 'conditions.sim.backend'"},
      {"factor",
       "conditions:\n  sim: {backend: lut}\nfactors:\n  - {key: a.b, values: [1], "
       "conditions: [real]}\n",
       "conditions"},
      {"config key", "conditions:\n  sim: {backend: lut, set: {lut.bal_model: box}}\n",
       "bal_model"},
      {"metric", "conditions:\n  sim: {backend: lut}\nmetrics: [fitness, speed]\n",
       ":5: key 'metrics'"},
      {"evolve seeds",
       "evolve:\n  - {config: configs/ball_homing.yaml, seeds: [1, 1]}\nconditions:\n  sim: "
       "{backend: lut}\n",
       ":4: key 'evolve[0].seeds'"},
      {"evolve task",
       "evolve:\n  - {config: configs/ball_pushing.yaml, seeds: [1]}\nconditions:\n  sim: "
       "{backend: lut}\n",
       "runs task ball_pushing"},
      {"evolve key",
       "evolve:\n  - {config: configs/ball_homing.yaml, seeds: [1], set: {gp.popluation: 4}}\n"
       "conditions:\n  sim: {backend: lut}\n",
       "popluation"},
  };
  for (const BadStudy& c : cases) {
    const std::string file = Write(std::string(c.name) + ".yaml", head + c.text);
    const std::string out = dir_ / (std::string("out-") + c.name);
    const RunResult r = Study(file, out, 1);
    EXPECT_EQ(r.exit_code, 2) << c.name << ": " << r.err;
    EXPECT_NE(r.err.find(c.expect), std::string::npos) << c.name << ": " << r.err;
    EXPECT_FALSE(std::filesystem::exists(out)) << c.name << ": nothing written";
  }
}

}  // namespace
}  // namespace evoball::cli
