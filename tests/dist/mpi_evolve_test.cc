// Island evolution over MPI and sweeps, run through the real binary under mpirun on loopback.

#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "dist/mpi_session.h"
#include "mpirun_test.h"

extern char** environ;

namespace evoball::dist {
namespace {

namespace fs = std::filesystem;

const std::string kBinary = std::string(EVOBALL_BINARY_DIR) + "/src/cli/evoball";
const std::string kMultiplexer =
    std::string(EVOBALL_SOURCE_DIR) + "/configs/bench/multiplexer6.yaml";

std::string Slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// stats.csv without its last (seconds, wall time) column.
std::string WithoutSeconds(const std::string& csv) {
  std::istringstream in(csv);
  std::string line, out;
  while (std::getline(in, line)) out += line.substr(0, line.rfind(',')) + "\n";
  return out;
}

// spawns argv in its own process group; returns the pid (== pgid).
pid_t Spawn(const std::vector<std::string>& args) {
  std::vector<std::string> copy = args;
  std::vector<char*> argv;
  for (auto& a : copy) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETPGROUP);
  posix_spawnattr_setpgroup(&attr, 0);
  pid_t pid = 0;
  EXPECT_EQ(posix_spawnp(&pid, argv[0], nullptr, &attr, argv.data(), environ), 0);
  posix_spawnattr_destroy(&attr);
  return pid;
}

int Wait(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

std::vector<std::string> Mpirun(int ranks, std::vector<std::string> args) {
  std::vector<std::string> cmd{"mpirun", "--oversubscribe",     "--allow-run-as-root",
                               "-np",    std::to_string(ranks), "--mca",
                               "btl",    "self,vader,tcp",      kBinary};
  cmd.insert(cmd.end(), args.begin(), args.end());
  return cmd;
}

class MpiTest : public testing::MpirunTest {
 protected:
  MpiTest() : MpirunTest("evoball_mpi_") {}
  std::vector<std::string> Evolve(const fs::path& out, std::vector<std::string> extra) {
    std::vector<std::string> a{"evolve",
                               kMultiplexer,
                               "--islands",
                               "mpi",
                               "--seed",
                               "5",
                               "--out",
                               out.string(),
                               "--quiet",
                               "--set",
                               "gp.islands.migration_interval=2",
                               "--set",
                               "gp.islands.migrants=2",
                               "--set",
                               "stop_at_max_fitness=false"};
    a.insert(a.end(), extra.begin(), extra.end());
    return a;
  }
};

// runs args (no spaces in them) through the shell; stdout and stderr into out and err.
int RunCaptured(const std::vector<std::string>& args, const fs::path& out, const fs::path& err) {
  std::string cmd;
  for (const auto& a : args) cmd += a + " ";
  const int status = std::system((cmd + ">" + out.string() + " 2>" + err.string()).c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128;
}

void ExpectSameRun(const fs::path& a, const fs::path& b, int ranks) {
  EXPECT_EQ(Slurp(a / "best.sexpr"), Slurp(b / "best.sexpr"));
  EXPECT_FALSE(Slurp(a / "best.sexpr").empty());
  EXPECT_EQ(WithoutSeconds(Slurp(a / "stats.csv")), WithoutSeconds(Slurp(b / "stats.csv")));
  for (int r = 0; r < ranks; ++r) {
    const std::string name = "island" + std::to_string(r) + ".stats.csv";
    EXPECT_EQ(WithoutSeconds(Slurp(a / name)), WithoutSeconds(Slurp(b / name))) << name;
  }
}

TEST_F(MpiTest, TwoAndFourRanksAreDeterministic) {
  for (int ranks : {2, 4}) {
    const fs::path a = dir_ / ("a" + std::to_string(ranks)),
                   b = dir_ / ("b" + std::to_string(ranks));
    const std::vector<std::string> extra{"--set", "gp.generations=8", "--set", "gp.population=100"};
    ASSERT_EQ(Wait(Spawn(Mpirun(ranks, Evolve(a, extra)))), 0);
    ASSERT_EQ(Wait(Spawn(Mpirun(ranks, Evolve(b, extra)))), 0);
    ExpectSameRun(a, b, ranks);
    // 8 generations after the initial one: header + 9 rows; islands really differ.
    const std::string stats = Slurp(a / "stats.csv");
    EXPECT_EQ(std::count(stats.begin(), stats.end(), '\n'), 10);
    EXPECT_NE(WithoutSeconds(Slurp(a / "island0.stats.csv")),
              WithoutSeconds(Slurp(a / "island1.stats.csv")));
    EXPECT_NE(Slurp(a / "checkpoint.state").find("ranks=" + std::to_string(ranks)),
              std::string::npos);
  }
}

TEST_F(MpiTest, ResumeAfterKillMatchesAnUninterruptedRun) {
  const std::vector<std::string> extra{"--set", "gp.generations=30", "--set", "gp.population=300"};
  const fs::path straight = dir_ / "straight", killed = dir_ / "killed";
  ASSERT_EQ(Wait(Spawn(Mpirun(2, Evolve(straight, extra)))), 0);
  const pid_t pid = Spawn(Mpirun(2, Evolve(killed, extra)));
  // wait (bounded) until a checkpoint past generation 3 exists, then kill the whole job.
  bool seen = false;
  for (int i = 0; i < 600000 && !seen; ++i) {
    const std::string m = Slurp(killed / "checkpoint.state");
    const auto pos = m.find("generation=");
    if (pos != std::string::npos && std::stoi(m.substr(pos + 11)) >= 3) seen = true;
    if (!seen) usleep(1000);
  }
  ASSERT_TRUE(seen) << "no checkpoint appeared";
  kill(-pid, SIGKILL);
  Wait(pid);
  ASSERT_EQ(Slurp(killed / "provenance.json").find("\"finished\""), std::string::npos)
      << "the run ended before it could be killed";
  ASSERT_EQ(Wait(Spawn(
                Mpirun(2, {"evolve", "--resume", killed.string(), "--islands", "mpi", "--quiet"}))),
            0);
  ExpectSameRun(straight, killed, 2);
}

TEST_F(MpiTest, ResumeWithAnotherRankCountIsRefused) {
  const fs::path run = dir_ / "run";
  ASSERT_EQ(Wait(Spawn(Mpirun(2, Evolve(run, {"--set", "gp.generations=2"})))), 0);
  EXPECT_EQ(Wait(Spawn(Mpirun(1, {"evolve", "--resume", run.string(), "--islands", "mpi"}))), 2);
}

TEST_F(MpiTest, SweepRunsEveryJobOnceAndSkipsFinishedOnes) {
  const fs::path plan = dir_ / "sweep.yaml";
  std::ofstream(plan) << "out: " << (dir_ / "sweep").string() << "\nconfigs: [" << kMultiplexer
                      << "]\nseeds: [1, 2, 3]\nsets: [gp.generations=3]\n";
  ASSERT_EQ(Wait(Spawn(Mpirun(3, {"sweep", plan.string()}))), 0);
  const std::string csv = Slurp(dir_ / "sweep" / "sweep.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 4) << csv;
  for (int s = 1; s <= 3; ++s)
    EXPECT_TRUE(
        fs::exists(dir_ / "sweep" / "multiplexer6" / ("s" + std::to_string(s)) / "best.sexpr"));
  EXPECT_EQ(csv.find("failed"), std::string::npos) << csv;
  // a second sweep finds every run finished.
  ASSERT_EQ(Wait(Spawn(Mpirun(2, {"sweep", plan.string()}))), 0);
  const std::string again = Slurp(dir_ / "sweep" / "sweep.csv");
  std::istringstream rows(again);
  std::string row;
  std::getline(rows, row);
  int skipped = 0;
  while (std::getline(rows, row)) skipped += row.find(",skipped,") != std::string::npos;
  EXPECT_EQ(skipped, 3) << again;
}

// the labelled lines of a finished run are those of plain evolve; a job of one rank says so.
TEST_F(MpiTest, PrintsTheLabelledLinesOfPlainEvolve) {
  const fs::path out = dir_ / "labelled";
  ASSERT_EQ(RunCaptured(
                Mpirun(2, Evolve(out, {"--set", "gp.generations=2", "--set", "gp.population=100"})),
                dir_ / "stdout", dir_ / "stderr"),
            0)
      << Slurp(dir_ / "stderr");
  const std::string printed = "\n" + Slurp(dir_ / "stdout");
  for (const char* label : {"run folder: ", "evolution best: ", "best fitness: ", "held out: "})
    EXPECT_NE(printed.find(std::string("\n") + label), std::string::npos) << label << printed;
  EXPECT_NE(Slurp(out / "best.sexpr").find("\n; held out: "), std::string::npos);
  EXPECT_EQ(Slurp(dir_ / "stderr").find("single MPI rank"), std::string::npos);
  ASSERT_EQ(RunCaptured(Mpirun(1, Evolve(dir_ / "one", {"--set", "gp.generations=1", "--set",
                                                        "gp.population=100"})),
                        dir_ / "stdout1", dir_ / "stderr1"),
            0)
      << Slurp(dir_ / "stderr1");
  EXPECT_NE(Slurp(dir_ / "stderr1").find("warning: --islands mpi with a single MPI rank"),
            std::string::npos)
      << Slurp(dir_ / "stderr1");
}

// What a run printed without its numbers: labelled lines cut after their label, the start line
// as "evolving", progress lines with every number but "g/G" as '#'.
std::vector<std::string> Shapes(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("gen ", 0) == 0) {
      // "gen 1/2  best 60  mean 41.25  830 evals/s  ETA 4s" -> "gen 1/2 best # mean # # evals/s ETA
      // #"
      std::istringstream words(line);
      std::string w, shape;
      for (int i = 0; words >> w; ++i) {
        const bool number = i != 1 && (std::isdigit(static_cast<unsigned char>(w[0])) ||
                                       w[0] == '-' || w[0] == '?' || w == "inf" || w == "nan");
        shape += (number ? std::string("#") : w) + " ";
      }
      out.push_back(shape);
    } else if (line.rfind("evolving ", 0) == 0) {
      out.push_back("evolving");
    } else if (line.find(": ") != std::string::npos) {
      out.push_back(line.substr(0, line.find(": ") + 1));
    }
  }
  return out;
}

// a homing run prints the same labelled lines and the same progress lines (one per generation,
// in the format of plain evolve) locally and under mpirun -np 3.
TEST_F(MpiTest, HomingPrintsTheSameLinesLocallyAndUnderMpirun) {
  const std::vector<std::string> small = {"--seed", "4",
                                          "--set",  "gp.generations=2",
                                          "--set",  "gp.population=6",
                                          "--set",  "trials.steps=30",
                                          "--set",  "trials.select_candidates=2",
                                          "--set",  "trials.select_repeats=1",
                                          "--set",  "trials.repeats=1"};
  const std::string config = std::string(EVOBALL_SOURCE_DIR) + "/configs/ball_homing.yaml";
  std::vector<std::string> local = {
      kBinary, "evolve", config, "--threads", "1", "--out", (dir_ / "local").string()};
  local.insert(local.end(), small.begin(), small.end());
  ASSERT_EQ(RunCaptured(local, dir_ / "local.out", dir_ / "local.err"), 0)
      << Slurp(dir_ / "local.err");
  std::vector<std::string> mpi = {"evolve",    config, "--islands", "mpi",
                                  "--threads", "1",    "--out",     (dir_ / "mpi").string()};
  mpi.insert(mpi.end(), small.begin(), small.end());
  ASSERT_EQ(RunCaptured(Mpirun(3, mpi), dir_ / "mpi.out", dir_ / "mpi.err"), 0)
      << Slurp(dir_ / "mpi.err");
  const std::vector<std::string> labels = {
      "run folder:", "evolution best:", "best fitness:", "held out:"};
  const std::vector<std::string> local_out = Shapes(Slurp(dir_ / "local.out"));
  std::vector<std::string> mpi_out = Shapes(Slurp(dir_ / "mpi.out"));
  EXPECT_EQ(local_out, labels) << Slurp(dir_ / "local.out");
  ASSERT_EQ(mpi_out.size(), labels.size() + 1) << Slurp(dir_ / "mpi.out");
  EXPECT_EQ(mpi_out.back(), "mpi islands:");
  mpi_out.pop_back();
  EXPECT_EQ(mpi_out, labels) << Slurp(dir_ / "mpi.out");
  // stderr: the start line, then "gen g/2  best # mean # # evals/s ETA #" for g = 0, 1, 2
  const std::vector<std::string> local_err = Shapes(Slurp(dir_ / "local.err"));
  const std::vector<std::string> mpi_err = Shapes(Slurp(dir_ / "mpi.err"));
  ASSERT_EQ(local_err.size(), 4u) << Slurp(dir_ / "local.err");
  EXPECT_EQ(local_err[0], "evolving");
  EXPECT_EQ(local_err[1], "gen 0/2 best # mean # # evals/s ETA # ") << Slurp(dir_ / "local.err");
  EXPECT_EQ(local_err[3].substr(0, 8), "gen 2/2 ");
  EXPECT_EQ(mpi_err, local_err) << Slurp(dir_ / "mpi.err");
  // the folder's log has the same progress lines as the terminal
  EXPECT_NE(Slurp(dir_ / "mpi/log.txt").find(" gen 2/2  best "), std::string::npos)
      << Slurp(dir_ / "mpi/log.txt");
}

}  // namespace
}  // namespace evoball::dist
