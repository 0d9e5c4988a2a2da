// End-to-end regression tests of malformed input on the built binary: tables, sensor tables,
// controllers and flags that were once accepted (exit 0, or a crash) give exit status 2 with a
// message naming the file and line (or the flag) and the key, and write nothing; `study` and
// `dataset` refuse a folder another process holds, naming its pid.

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "cli_runner.h"
#include "io/folder_lock.h"

namespace evoball::cli {
namespace {

namespace fs = std::filesystem;

const std::string kSource = EVOBALL_SOURCE_DIR;
const std::string kHoming = kSource + "/configs/ball_homing.yaml";
const std::string kController =
    kSource + "/docs/results/transfer-homing-live/controllers/homing-s1.sexpr";

struct Case {
  std::vector<std::string> args;      ///< evoball's arguments
  std::vector<std::string> expected;  ///< substrings of stderr
};

class BadInputTest : public ::testing::Test {
 protected:
  void SetUp() override { ASSERT_TRUE(fs::exists(EvoballBinary())) << EvoballBinary(); }
  std::string Write(const std::string& name, const std::string& text) {
    const std::string path = dir_ / name;
    std::ofstream(path, std::ios::binary) << text;
    return path;
  }
  // runs every case: exit 2, the expected fragments on stderr, nothing at `out`.
  void ExpectRefused(const std::vector<Case>& cases, const std::string& out) {
    for (const Case& c : cases) {
      std::string line;
      for (const auto& a : c.args) line += a + " ";
      SCOPED_TRACE(line);
      const RunResult r = RunEvoball(c.args, captures_.path());
      EXPECT_EQ(r.exit_code, 2) << r.err;
      for (const auto& e : c.expected) EXPECT_NE(r.err.find(e), std::string::npos) << r.err;
      EXPECT_EQ(r.err.find("internal error"), std::string::npos) << r.err;
      EXPECT_FALSE(fs::exists(out)) << "nothing may be written";
    }
  }
  TempDir dir_, captures_;
};

// text with its 1-based line `line` replaced.
std::string WithLine(const std::string& text, int line, const std::string& replacement) {
  std::size_t begin = 0;
  for (int i = 1; i < line; ++i) begin = text.find('\n', begin) + 1;
  return text.substr(0, begin) + replacement + text.substr(text.find('\n', begin));
}

TEST_F(BadInputTest, TablesWithImpossibleValuesAreRefusedBeforeTheRun) {
  const std::string odometry = Slurp(kSource + "/data/odometry.txt");
  ASSERT_NE(odometry.find("\n0 0 -16.04800 "), std::string::npos);
  const int row = 7;  // "0 0 ..." in data/odometry.txt
  const std::string huge = Write("huge.txt", WithLine(odometry, row, "0 0 1e20 0.1 -15.9 0.2"));
  const std::string step = Write("step.txt", WithLine(odometry, 4, "step_s 0.1"));
  const std::string ball = Slurp(kSource + "/data/sensors/default_ball_detector.yaml");
  const std::string half =
      Write("half.yaml", ball.substr(0, ball.rfind("\n  - class:", ball.size() / 2) + 1));
  const std::string noise = Slurp(kSource + "/data/ir_noise.txt");
  const std::string wide_noise =
      Write("noise.txt", noise.substr(0, noise.find("0.0000 0.0500 ")) + "0.0000 0.0500 7\n" +
                             noise.substr(noise.find('\n', noise.find("0.0000 0.0500 ")) + 1));
  const std::string out = dir_ / "never";
  ExpectRefused(
      {
          {{"evolve", kHoming, "--out", out, "--set", "tables.odometry=" + huge},
           {huge + ":7: key 'left_mean_mm'", "1e+20 mm is outside [-200, 200] mm"}},
          {{"evolve", kHoming, "--out", out, "--set", "tables.odometry=" + step},
           {step + ":4: key 'step_s'", "0.1 s", "0.2 s"}},
          {{"evolve", kHoming, "--out", out, "--set", "sensor_tables.ball_detector=" + half},
           {half, "key 'entries'", "is required"}},
          {{"evolve", kHoming, "--out", out, "--set", "tables.ir_noise=" + wide_noise},
           {wide_noise, "key 'sd'", "larger than the whole reading range"}},
          {{"eval", kController, "--config", kHoming, "--out", out, "--set",
            "tables.odometry=" + huge},
           {huge + ":7: key 'left_mean_mm'"}},
      },
      out);
}

TEST_F(BadInputTest, ControllersWithImpossibleValuesAreRefused) {
  const std::string sexpr = Slurp(kController);
  const std::size_t at = sexpr.find("(GE ball ir6)");
  ASSERT_NE(at, std::string::npos) << sexpr;
  const int line = 1 + static_cast<int>(std::count(sexpr.begin(), sexpr.begin() + at, '\n'));
  auto with_constant = [&](const std::string& c) {
    return sexpr.substr(0, at) + "(GE ball " + c + ")" + sexpr.substr(at + 13);
  };
  const std::string out = dir_ / "never";
  std::vector<Case> cases;
  const std::string good = Write("good.sexpr", with_constant("0.5"));
  const RunResult ok = RunEvoball(
      {"eval", good, "--config", kHoming, "--out", dir_ / "ok", "--set", "trials.steps=5"},
      captures_.path());
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
  for (const char* c : {"nan", "inf", "1e308", "-5"}) {
    const std::string file = Write(std::string("c-") + c + ".sexpr", with_constant(c));
    cases.push_back({{"eval", file, "--config", kHoming, "--out", out},
                     {file + ":" + std::to_string(line) + ":",
                      std::string("constant '") + c + "' is outside"}});
  }
  // a primitive file whose fitness is not a number
  const std::string primitive = Slurp(kSource + "/configs/primitives/spiralling_s3.txt");
  const std::size_t f = primitive.find("\nfitness ") + 1;
  ASSERT_GT(f, 0u) << primitive;
  const std::string file = Write("fitness.txt", primitive.substr(0, f) + "fitness nan" +
                                                    primitive.substr(primitive.find('\n', f)));
  const int fline =
      1 + static_cast<int>(std::count(primitive.begin(), primitive.begin() + f, '\n'));
  cases.push_back(
      {{"eval", file, "--config", kSource + "/configs/ball_spiralling.yaml", "--out", out},
       {file + ":" + std::to_string(fline) + ": key 'fitness'", "finite number"}});
  ExpectRefused(cases, out);
}

TEST_F(BadInputTest, FlagsOutOfRangeNameTheFlag) {
  const std::string out = dir_ / "never";
  const std::string strip = out + "/strip.png";
  ExpectRefused(
      {
          {{"evolve", kHoming, "--out", out, "--seed", "18446744073709551616"},
           {"--seed", "18446744073709551616", "larger than 18446744073709551615"}},
          {{"evolve", kHoming, "--out", out, "--seed", "99999999999999999999999"}, {"--seed"}},
          {{"eval", kController, "--config", kHoming, "--out", out, "--seed", "-1"},
           {"--seed", "non-negative integer", "'-1'"}},
          {{"eval", kController, "--config", kHoming, "--out", out, "--seed",
            "18446744073709551616"},
           {"--seed"}},
          {{"eval", kController, "--config", kHoming, "--out", ""}, {"--out", "is empty"}},
          {{"study", kHoming, "--out", ""}, {"--out", "is empty"}},
          {{"render", "--pose", "0.4,0.35,nan", "--out", strip}, {"--pose", "'nan'", "finite"}},
          {{"render", "--pose", "0.4,inf,0", "--out", strip}, {"--pose", "finite"}},
          {{"render", "--pose", "0.4,0.35,0", "--ball", "nan,0.3", "--out", strip},
           {"--ball", "finite"}},
          {{"render", "--pose", "0.4,0.35,0", "--spin-dps", "nan", "--out", strip},
           {"--spin-dps", "[-3600, 3600]"}},
          {{"render", "--pose", "0.4,0.35,0", "--spin-dps", "1e9", "--out", strip}, {"--spin-dps"}},
          {{"render", "--pose", "0.4,0.35,0", "--seed", "-3", "--out", strip}, {"--seed"}},
          // camera values from flags are checked by config::ValidateCamera, naming the flag
          {{"render", "--pose", "0.4,0.35,0", "--set", "camera.pixels=32", "--set",
            "camera.output_pixels=32", "--pixels", "64", "--out", strip},
           {"key '--pixels'", "must be the full count or its 1/2 or 1/4 (32, 16 or 8), got 64"}},
          {{"render", "--pose", "0.4,0.35,0", "--set", "camera.fov_deg=150", "--out", strip},
           {"--set camera.fov_deg=150", "camera.fov_deg", "must be in (1, 120], got 150"}},
          {{"sensor", "characterise", "ball_detector", "--dataset", dir_ / "none", "--out",
            out + "/t.yaml", "--bins", "0"},
           {"--bins", "2..1000", "got 0"}},
          {{"sensor", "characterise", "ball_detector", "--dataset", dir_ / "none", "--out",
            out + "/t.yaml", "--alpha", "nan"},
           {"--alpha", "(0, 1)"}},
          {{"sensor", "characterise", "ball_detector", "--dataset", dir_ / "none", "--out",
            out + "/t.yaml", "--alpha", "1.5"},
           {"--alpha"}},
          {{"sensor", "characterise", "ball_detector", "--dataset", dir_ / "none", "--out",
            out + "/t.yaml", "--min-bucket", "0"},
           {"--min-bucket", "got 0"}},
          // were accepted (exit 0, tables written) before the flag had a check
          {{"calibrate", "--out", out, "--cylinder-radius-mm", "nan"},
           {"--cylinder-radius-mm", "expected a number > 0, got 'nan'"}},
          {{"calibrate", "--out", out, "--cylinder-radius-mm", "-5"},
           {"--cylinder-radius-mm", "got '-5'"}},
          // said "not in range 0.000000 to" and the 309 digits of the largest double
          {{"eval", kController, "--config", kHoming, "--out", out, "--trials", "0"},
           {"--trials: expected a number > 0, got '0'"}},
          {{"evolve", kHoming, "--out", out, "--mpi-timeout-s", "-1"},
           {"--mpi-timeout-s: expected a number > 0, got '-1'"}},
      },
      out);
}

TEST_F(BadInputTest, StudyAndDatasetRefuseAFolderAnotherProcessHolds) {
  const std::string pid = "pid " + std::to_string(::getpid());
  std::string study = "config: configs/ball_homing.yaml\ncontrollers:\n  - " + kController +
                      "\nconditions:\n  sim: {backend: lut, set: {trials.steps: 20}}\n"
                      "trials: {repeats: 1, seed: 3}\nmetrics: [fitness]\nbootstrap: 200\n";
  const std::string file = Write("study.yaml", study);
  const std::string out = dir_ / "study";
  ASSERT_EQ(RunEvoball({"study", file, "--out", out, "--quiet"}, captures_.path()).exit_code, 0);
  const auto before = Snapshot(out);
  ASSERT_TRUE(before.count("summary.json"));
  {
    const io::FolderLock holder = io::FolderLock::Acquire(out, "test");
    for (const std::vector<std::string>& args :
         {std::vector<std::string>{"study", file, "--out", out, "--resume", "--quiet"},
          std::vector<std::string>{"study", file, "--out", out, "--quiet"}}) {
      const RunResult r = RunEvoball(args, captures_.path());
      EXPECT_EQ(r.exit_code, 2) << r.err;
      EXPECT_NE(r.err.find(pid), std::string::npos) << r.err;
      EXPECT_NE(r.err.find(out), std::string::npos) << r.err;
      EXPECT_EQ(Snapshot(out), before) << "the refused writer touched the folder";
    }
  }
  // released: the resume runs (every cell is done: the same results)
  const RunResult resumed =
      RunEvoball({"study", file, "--out", out, "--resume", "--quiet"}, captures_.path());
  EXPECT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_EQ(Snapshot(out), before);

  // a dataset folder held by another process: refused before rendering, with or without --force
  const std::string data = dir_ / "data";
  fs::create_directories(data);
  { std::ofstream(data + "/keep.txt") << "mine"; }
  const io::FolderLock holder = io::FolderLock::Acquire(data, "test");
  const std::string config = kSource + "/configs/datasets/default.yaml";
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"dataset", config, "--out", data, "--force"},
        std::vector<std::string>{"dataset", config, "--out", data}}) {
    const RunResult r = RunEvoball(args, captures_.path());
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find(pid), std::string::npos) << r.err;
    EXPECT_EQ(Slurp(data + "/keep.txt"), "mine");
    EXPECT_EQ(Snapshot(data).size(), 1u);
  }
}

}  // namespace
}  // namespace evoball::cli
