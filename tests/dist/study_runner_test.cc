// `evoball study` under mpirun: cells (and the study's evolve runs) handed out over ranks give
// the same bytes as the local run.

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "dist/mpi_session.h"
#include "mpirun_test.h"

namespace evoball::dist {
namespace {

namespace fs = std::filesystem;

const std::string kBinary = std::string(EVOBALL_BINARY_DIR) + "/src/cli/evoball";

std::string Slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// runs a shell command in the source tree (the study's paths are relative to it); its exit
// status.
int Shell(const std::string& command) {
  const int status =
      std::system(("cd " + std::string(EVOBALL_SOURCE_DIR) + " && " + command).c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128;
}

std::string Mpirun(int ranks) {
  return "mpirun --oversubscribe --allow-run-as-root -np " + std::to_string(ranks) +
         " --mca btl self,vader,tcp ";
}

class MpiStudyTest : public testing::MpirunTest {
 protected:
  MpiStudyTest() : MpirunTest("evoball_mpi_study_") {}
};

TEST_F(MpiStudyTest, ThreeRanksGiveTheBytesOfTheLocalRun) {
  const fs::path study = dir_ / "study.yaml";
  std::ofstream(study)
      << "config: configs/ball_homing.yaml\n"
         "controllers: [docs/results/transfer-homing-live/controllers/homing-s1.sexpr,\n"
         "              docs/results/transfer-homing-live/controllers/homing-s2.sexpr]\n"
         "evolve:\n"
         "  - {name: tiny, config: configs/ball_homing.yaml, seeds: [5, 6],\n"
         "     set: {gp.population: 8, gp.generations: 1, trials.steps: 40, trials.repeats: 1}}\n"
         "conditions:\n"
         "  sim: {backend: lut, set: {trials.steps: 60}}\n"
         "  reality: {backend: lut, set: {trials.steps: 60, lut.ir_noise: false}}\n"
         "trials: {repeats: 1, seed: 11}\n"
         "bootstrap: 200\n";
  const std::string local = (dir_ / "local").string(), ranks = (dir_ / "ranks").string();
  const std::string args = " study " + study.string() + " --quiet --out ";
  ASSERT_EQ(Shell(kBinary + args + local + " --threads 2"), 0);
  ASSERT_EQ(Shell(Mpirun(3) + kBinary + args + ranks), 0);
  for (const char* f : {"trials.csv", "cells.csv", "summary.json", "summary.md"}) {
    EXPECT_FALSE(Slurp(fs::path(local) / f).empty()) << f;
    EXPECT_EQ(Slurp(fs::path(local) / f), Slurp(fs::path(ranks) / f)) << f;
  }
  for (const char* run : {"s5", "s6"})
    EXPECT_EQ(Slurp(fs::path(local) / "runs/tiny" / run / "best.sexpr"),
              Slurp(fs::path(ranks) / "runs/tiny" / run / "best.sexpr"))
        << run;
  // 4 controllers x 2 conditions
  EXPECT_TRUE(fs::exists(fs::path(ranks) / "cells/00007.csv"));
  // a second job over the finished folder keeps it (every cell and run found done).
  ASSERT_EQ(Shell(Mpirun(2) + kBinary + args + ranks + " --resume"), 0);
  EXPECT_EQ(Slurp(fs::path(local) / "summary.json"), Slurp(fs::path(ranks) / "summary.json"));
  // a bad folder is refused with exit 2 and no rank left waiting.
  EXPECT_EQ(Shell(Mpirun(3) + kBinary + args + ranks + " 2>/dev/null"), 2);
}

}  // namespace
}  // namespace evoball::dist
