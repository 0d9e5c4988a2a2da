// End-to-end tests of `evoball evolve` on the built binary: determinism across thread counts,
// SIGKILL + --resume, refusal to overwrite, and bad input (exit status 2, nothing written).

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <thread>

#include "cli_runner.h"
#include "io/folder_lock.h"

namespace evoball::cli {
namespace {

namespace fs = std::filesystem;

const std::string kConfig = std::string(EVOBALL_SOURCE_DIR) + "/configs/bench/multiplexer6.yaml";

// small, fast settings shared by every run here: it must not stop early at 64/64, so that the
// kill test always has generations left to kill.
std::vector<std::string> Small(int generations) {
  return {"--set",  "gp.generations=" + std::to_string(generations),
          "--set",  "gp.population=200",
          "--set",  "stop_at_max_fitness=false",
          "--quiet"};
}

std::vector<std::string> Args(std::vector<std::string> head, const std::vector<std::string>& tail) {
  head.insert(head.end(), tail.begin(), tail.end());
  return head;
}

// the generation in checkpoint.state's header, -1 when absent or unreadable.
int CheckpointGeneration(const std::string& folder) {
  const std::string text = Slurp(folder + "/checkpoint.state");
  const auto at = text.find(" generation=");
  if (at == std::string::npos) return -1;
  return std::atoi(text.c_str() + at + 12);
}

class EvolveTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(fs::exists(EvoballBinary())) << EvoballBinary();
    ASSERT_TRUE(fs::exists(kConfig)) << kConfig;
  }
  TempDir dir_;
  TempDir captures_;
};

TEST_F(EvolveTest, VersionPrintsVersionAndCommit) {
  for (const char* flag : {"--version", "version"}) {
    const RunResult r = RunEvoball({flag}, captures_.path());
    EXPECT_EQ(r.exit_code, 0) << flag;
    EXPECT_EQ(r.out.rfind("evoball 0.", 0), 0u) << r.out;
    EXPECT_NE(r.out.find("(commit "), std::string::npos) << r.out;
  }
  const RunResult help = RunEvoball({"evolve", "--help"}, captures_.path());
  EXPECT_EQ(help.exit_code, 0);
  for (const char* flag : {"--seed", "--threads", "--out", "--resume", "--force", "--set"})
    EXPECT_NE(help.out.find(flag), std::string::npos) << flag;
}

TEST_F(EvolveTest, RunFolderHoldsEveryFileAndThreadCountDoesNotMatter) {
  const std::string one = dir_ / "t1", two = dir_ / "t2";
  const RunResult r1 =
      RunEvoball(Args({"evolve", kConfig, "--seed", "3", "--threads", "1", "--out", one}, Small(6)),
                 captures_.path());
  ASSERT_EQ(r1.exit_code, 0) << r1.err;
  const RunResult r2 =
      RunEvoball(Args({"evolve", kConfig, "--seed", "3", "--threads", "2", "--out", two}, Small(6)),
                 captures_.path());
  ASSERT_EQ(r2.exit_code, 0) << r2.err;
  EXPECT_NE(r1.out.find("run folder: " + one), std::string::npos) << r1.out;

  for (const char* name :
       {"config.yaml", "provenance.json", "stats.csv", "best.sexpr", "checkpoint.state", "log.txt"})
    EXPECT_TRUE(fs::is_regular_file(one + "/" + name)) << name;
  const std::string stats = Slurp(one + "/stats.csv");
  EXPECT_EQ(stats.rfind("generation,best,mean,median,worst,mean_size,mean_depth,evaluations,"
                        "seconds\n",
                        0),
            0u);
  EXPECT_EQ(std::count(stats.begin(), stats.end(), '\n'), 1 + 7) << "header + generations 0..6";
  EXPECT_EQ(Slurp(one + "/best.sexpr"), Slurp(two + "/best.sexpr"));
  EXPECT_EQ(WithoutSeconds(stats), WithoutSeconds(Slurp(two + "/stats.csv")));
  EXPECT_EQ(Slurp(one + "/config.yaml"), Slurp(two + "/config.yaml"));
  EXPECT_NE(Slurp(one + "/config.yaml").find("seed: 3"), std::string::npos);
  EXPECT_NE(Slurp(one + "/best.sexpr").find("(ROOT"), std::string::npos);

  const auto p = nlohmann::json::parse(Slurp(one + "/provenance.json"));
  EXPECT_EQ(p["seed"], 3);
  EXPECT_EQ(p["threads"], 1);
  EXPECT_EQ(p["status"], "finished");
  EXPECT_FALSE(p["commit"].get<std::string>().empty());
  EXPECT_TRUE(p["end_time"].is_string());
  EXPECT_EQ(p["command_line"][0], "evoball");
  EXPECT_EQ(nlohmann::json::parse(Slurp(two + "/provenance.json"))["threads"], 2);
  EXPECT_NE(Slurp(one + "/log.txt").find("gen 6/6"), std::string::npos);
}

TEST_F(EvolveTest, KilledRunResumesToTheUninterruptedResult) {
  const int generations = 40;
  const std::string reference = dir_ / "reference", killed = dir_ / "killed";
  const auto small = Args({"--set", "checkpoint_every=2"}, Small(generations));
  const RunResult ref = RunEvoball(
      Args({"evolve", kConfig, "--seed", "5", "--threads", "2", "--out", reference}, small),
      captures_.path());
  ASSERT_EQ(ref.exit_code, 0) << ref.err;

  int killed_at = -1;
  {
    Child child(Args({"evolve", kConfig, "--seed", "5", "--threads", "2", "--out", killed}, small),
                captures_ / "killed");
    ASSERT_TRUE(child.started());
    // bounded poll: wait for a checkpoint at generation >= 4, then kill without warning.
    for (int i = 0; i < 600000 && !child.Exited(); ++i) {
      killed_at = CheckpointGeneration(killed);
      if (killed_at >= 4) break;
      std::this_thread::sleep_for(std::chrono::microseconds(100));
    }
    ASSERT_FALSE(child.Exited()) << "the run ended before it could be killed: " << child.Stderr();
    child.Kill(SIGKILL);
    EXPECT_EQ(child.ExitCode(), 128 + SIGKILL);
  }
  ASSERT_GE(killed_at, 4);
  ASSERT_LT(CheckpointGeneration(killed), generations) << "killed mid-way";
  EXPECT_NE(Slurp(killed + "/best.sexpr"), "") << "files exist whole after the kill";

  const RunResult resumed =
      RunEvoball({"evolve", "--resume", killed, "--threads", "1", "--quiet"}, captures_.path());
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_EQ(Slurp(killed + "/best.sexpr"), Slurp(reference + "/best.sexpr"));
  EXPECT_EQ(WithoutSeconds(Slurp(killed + "/stats.csv")),
            WithoutSeconds(Slurp(reference + "/stats.csv")));
  EXPECT_EQ(CheckpointGeneration(killed), generations);
  const auto p = nlohmann::json::parse(Slurp(killed + "/provenance.json"));
  EXPECT_EQ(p["status"], "finished");
  EXPECT_EQ(p["resumed_at"].size(), 1u);
  EXPECT_NE(Slurp(killed + "/log.txt").find("resuming"), std::string::npos);

  // resuming a finished run changes no result.
  const std::string best = Slurp(killed + "/best.sexpr");
  const RunResult again = RunEvoball({"evolve", "--resume", killed, "--quiet"}, captures_.path());
  EXPECT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(Slurp(killed + "/best.sexpr"), best);
}

TEST_F(EvolveTest, ExistingFolderIsNeverOverwrittenWithoutForce) {
  const std::string out = dir_ / "run";
  ASSERT_EQ(
      RunEvoball(Args({"evolve", kConfig, "--out", out}, Small(2)), captures_.path()).exit_code, 0);
  const auto before = Snapshot(out);
  const RunResult refused = RunEvoball(
      Args({"evolve", kConfig, "--seed", "9", "--out", out}, Small(2)), captures_.path());
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_NE(refused.err.find(out), std::string::npos) << refused.err;
  EXPECT_NE(refused.err.find("--force"), std::string::npos) << refused.err;
  EXPECT_EQ(Snapshot(out), before);
  const RunResult forced =
      RunEvoball(Args({"evolve", kConfig, "--seed", "9", "--out", out, "--force"}, Small(2)),
                 captures_.path());
  EXPECT_EQ(forced.exit_code, 0) << forced.err;
  EXPECT_NE(Slurp(out + "/config.yaml").find("seed: 9"), std::string::npos);
}

TEST_F(EvolveTest, BadInputExitsTwoNamingFileLineAndKeyAndWritesNothing) {
  const std::string typo = dir_ / "typo.yaml";
  { std::ofstream(typo) << Slurp(kConfig) << "\npopulaton_typo: 3\n"; }
  const std::string typo_text = Slurp(typo);
  const auto typo_line = std::count(typo_text.begin(), typo_text.end(), '\n');
  const std::string dup = dir_ / "dup.yaml";
  { std::ofstream(dup) << "seed: 4\nseed: 5\n" << Slurp(kConfig); }
  struct Case {
    std::vector<std::string> args;
    std::vector<std::string> expected;  // substrings of stderr
  };
  const std::string out = dir_ / "never";
  const std::vector<Case> cases = {
      {{"evolve", typo, "--out", out},
       {typo + ":" + std::to_string(typo_line), "populaton_typo", "unknown key"}},
      {{"evolve", kConfig, "--out", out, "--set", "gp.populaton=3"}, {"gp.populaton"}},
      {{"evolve", kConfig, "--out", out, "--set", "gp.population=many"},
       {"--set gp.population=many: key 'gp.population': expected an integer, got 'many'"}},
      {{"evolve", kConfig, "--out", out, "--set", "gp.population=2147483647"},
       {"--set gp.population=2147483647: key 'gp.population': must be <= 1000000"}},
      {{"evolve", kConfig, "--out", out, "--set", "gp.islands.count=2147483647"},
       {"key 'gp.islands.count': must be <= 4096"}},
      {{"evolve", "/dev/zero", "--out", out}, {"/dev/zero: not a regular file"}},
      {{"evolve", dup, "--out", out},
       {dup + ":2: key 'seed': duplicate key (first given at line 1)"}},
      {{"evolve", kConfig, "--out", out, "--set", "checkpoint_every=0"}, {"checkpoint_every"}},
      {{"evolve", kConfig, "--out", out, "--set", "novalue"}, {"--set", "novalue"}},
      {{"evolve", dir_ / "missing.yaml", "--out", out}, {"missing.yaml"}},
      {{"evolve", kConfig, "--out", out, "--threads", "-1"}, {"--threads"}},
      {{"evolve", kConfig, "--out", out, "--threads", "100000"}, {"--threads", "256", "100000"}},
      {{"evolve", kConfig, "--out", out, "--bogus"}, {"--bogus"}},
      {{"evolve", kConfig, "--seed", "-4", "--out", out}, {"--seed"}},
      {{"evolve", "--out", out}, {"CONFIG"}},
      {{"evolve", kConfig, "--out", ""}, {"--out", "is empty"}},
  };
  for (const auto& c : cases) {
    const RunResult r = RunEvoball(c.args, captures_.path());
    EXPECT_EQ(r.exit_code, 2) << c.args.back() << ": " << r.err;
    for (const auto& e : c.expected) EXPECT_NE(r.err.find(e), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out)) << "nothing may be written for " << c.args.back();
  }
}

TEST_F(EvolveTest, ResumeRefusesAnotherConfigAndACorruptCheckpoint) {
  const std::string run = dir_ / "run";
  ASSERT_EQ(
      RunEvoball(Args({"evolve", kConfig, "--out", run}, Small(3)), captures_.path()).exit_code, 0);
  const auto before = Snapshot(run);

  const RunResult other_set = RunEvoball(
      {"evolve", "--resume", run, "--set", "gp.generations=4", "--quiet"}, captures_.path());
  EXPECT_EQ(other_set.exit_code, 2);
  EXPECT_NE(other_set.err.find(run + "/config.yaml:"), std::string::npos) << other_set.err;
  EXPECT_NE(other_set.err.find("gp.generations"), std::string::npos) << other_set.err;
  EXPECT_NE(other_set.err.find("another config"), std::string::npos) << other_set.err;

  const RunResult other_seed =
      RunEvoball({"evolve", kConfig, "--resume", run, "--seed", "77", "--quiet"}, captures_.path());
  EXPECT_EQ(other_seed.exit_code, 2);
  EXPECT_NE(other_seed.err.find("seed"), std::string::npos) << other_seed.err;

  const RunResult with_out =
      RunEvoball({"evolve", "--resume", run, "--out", dir_ / "x"}, captures_.path());
  EXPECT_EQ(with_out.exit_code, 2);
  EXPECT_EQ(Snapshot(run), before) << "refused resumes touch nothing";

  // a damaged checkpoint is refused and left as it was.
  std::string state = Slurp(run + "/checkpoint.state");
  state.resize(state.size() / 2);
  { std::ofstream(run + "/checkpoint.state", std::ios::binary | std::ios::trunc) << state; }
  const auto damaged = Snapshot(run);
  const RunResult corrupt = RunEvoball({"evolve", "--resume", run, "--quiet"}, captures_.path());
  EXPECT_EQ(corrupt.exit_code, 2);
  EXPECT_NE(corrupt.err.find(run + "/checkpoint.state"), std::string::npos) << corrupt.err;
  EXPECT_NE(corrupt.err.find("corrupt checkpoint"), std::string::npos) << corrupt.err;
  EXPECT_EQ(Snapshot(run), damaged);

  const RunResult not_a_run =
      RunEvoball({"evolve", "--resume", dir_ / "nothing-here"}, captures_.path());
  EXPECT_EQ(not_a_run.exit_code, 2);
  EXPECT_NE(not_a_run.err.find("--resume"), std::string::npos) << not_a_run.err;
}

// a second writer of a held run folder (--force into it, --resume of it) is refused with the
// holder's pid, exit 2, and changes nothing.
TEST_F(EvolveTest, SecondWriterOfAHeldFolderIsRefused) {
  const std::string out = dir_ / "held";
  ASSERT_EQ(
      RunEvoball(Args({"evolve", kConfig, "--seed", "3", "--out", out}, Small(1)), captures_.path())
          .exit_code,
      0);
  const std::string config = Slurp(out + "/config.yaml"), best = Slurp(out + "/best.sexpr");
  const io::FolderLock holder = io::FolderLock::Acquire(out, "test");
  const std::string pid = "pid " + std::to_string(::getpid());
  const RunResult force =
      RunEvoball(Args({"evolve", kConfig, "--seed", "4", "--out", out, "--force"}, Small(1)),
                 captures_.path());
  EXPECT_EQ(force.exit_code, 2) << force.err;
  EXPECT_NE(force.err.find(pid), std::string::npos) << force.err;
  EXPECT_NE(force.err.find(out), std::string::npos) << force.err;
  const RunResult resume = RunEvoball({"evolve", "--resume", out, "--quiet"}, captures_.path());
  EXPECT_EQ(resume.exit_code, 2) << resume.err;
  EXPECT_NE(resume.err.find(pid), std::string::npos) << resume.err;
  EXPECT_EQ(Slurp(out + "/config.yaml"), config);
  EXPECT_EQ(Slurp(out + "/best.sexpr"), best);
}

// a folder killed before its first checkpoint: the refusal does not recommend --resume.
TEST_F(EvolveTest, FolderWithoutCheckpointIsNotOfferedForResume) {
  const std::string out = dir_ / "early";
  fs::create_directories(out);
  { std::ofstream(out + "/config.yaml") << Slurp(kConfig); }
  const RunResult again =
      RunEvoball(Args({"evolve", kConfig, "--out", out}, Small(1)), captures_.path());
  EXPECT_EQ(again.exit_code, 2) << again.err;
  EXPECT_EQ(again.err.find("--resume"), std::string::npos) << again.err;
  EXPECT_NE(again.err.find("--force"), std::string::npos) << again.err;
}

// stdout's labelled figures, and best.sexpr with the same ones.
TEST_F(EvolveTest, FinishedRunPrintsLabelledFigures) {
  const std::string out = dir_ / "labelled";
  const RunResult r = RunEvoball(Args({"evolve", kConfig, "--seed", "3", "--out", out}, Small(2)),
                                 captures_.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* label : {"run folder: ", "evolution best: ", "best fitness: ", "held out: "})
    EXPECT_NE(("\n" + r.out).find(std::string("\n") + label), std::string::npos) << label << " in\n"
                                                                                 << r.out;
  const std::string best = Slurp(out + "/best.sexpr");
  const std::string held = r.out.substr(r.out.find("held out: "));
  EXPECT_NE(best.find("; " + held.substr(0, held.find('\n'))), std::string::npos) << best << "\n"
                                                                                  << r.out;
}

// a robot task with trials.select_candidates delivers the re-evaluated selection as best.sexpr:
// the same tree `eval --select-from` picks from the finished run.
TEST(EvolveSelectionTest, FinishedRunDeliversTheReevaluatedSelection) {
  TempDir dir;
  TempDir captures;
  const std::string config = std::string(EVOBALL_SOURCE_DIR) + "/configs/ball_homing.yaml";
  const std::string out = dir / "run";
  const std::vector<std::string> small = {"--set",  "gp.population=8",
                                          "--set",  "gp.generations=2",
                                          "--set",  "trials.select_candidates=4",
                                          "--set",  "trials.select_repeats=2",
                                          "--set",  "stop_at_max_fitness=false",
                                          "--quiet"};
  const RunResult run =
      RunEvoball(Args({"evolve", config, "--seed", "5", "--threads", "1", "--out", out}, small),
                 captures.path());
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const RunResult select = RunEvoball(
      {"eval", "--select-from", out, "--config", out + "/config.yaml", "--out", dir / "selected"},
      captures.path());
  ASSERT_EQ(select.exit_code, 0) << select.err;
  const std::string best = Slurp(out + "/best.sexpr");
  const std::string tree = best.substr(best.find("(ROOT"));
  const std::string selected = Slurp(std::string(dir / "selected") + "/selected_primitive.txt");
  // the re-evaluated fitness (8 starts x 2 repeats), not the one noisy evaluation of stats.csv
  const std::size_t at = selected.find("\nfitness ");
  ASSERT_NE(at, std::string::npos) << selected;
  const std::string fitness = selected.substr(at + 9, selected.find('\n', at + 1) - at - 9);
  EXPECT_NE(best.find("fitness " + fitness + ";"), std::string::npos) << best << "\n" << fitness;
  const std::string stats = Slurp(out + "/stats.csv");
  const std::string last = stats.substr(stats.rfind('\n', stats.size() - 2) + 1);
  EXPECT_EQ(last.find("," + fitness + ","), std::string::npos) << last;
  EXPECT_NE(selected.find(tree.substr(0, tree.size() - 1)), std::string::npos)
      << "best.sexpr:\n"
      << best << "\nselected:\n"
      << selected;
}

// Every shipped experiment config evaluates controllers in the bullet backend (one
// small generation, one repeat per start, no re-selection: seconds each).
TEST(EvolveBulletTest, EveryShippedExperimentConfigEvaluatesInBullet) {
  TempDir dir;
  TempDir captures;
  int configs = 0;
  for (const auto& entry : fs::directory_iterator(std::string(EVOBALL_SOURCE_DIR) + "/configs")) {
    if (entry.path().extension() != ".yaml") continue;
    ++configs;
    const std::string out = dir / entry.path().stem();
    const RunResult r =
        RunEvoball({"evolve", entry.path().string(), "--set", "backend=bullet", "--set",
                    "gp.population=8", "--set", "gp.generations=1", "--set", "trials.repeats=1",
                    "--set", "trials.select_candidates=0", "--set", "gp.cellular.enabled=false",
                    "--threads", "2", "--quiet", "--out", out},
                   captures.path());
    EXPECT_EQ(r.exit_code, 0) << entry.path() << ": " << r.err;
    EXPECT_NE(Slurp(out + "/config.yaml").find("backend: bullet"), std::string::npos)
        << entry.path();
    EXPECT_NE(Slurp(out + "/best.sexpr").find("(ROOT"), std::string::npos) << entry.path();
  }
  EXPECT_GE(configs, 6);
}

}  // namespace
}  // namespace evoball::cli
