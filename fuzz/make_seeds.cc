// Writes the seed inputs that no shipped file provides (docs/fuzzing.md): a
// checkpoint of the checkpoint target's run, trees in every language of the S-expression target,
// a packed small dataset, trajectories, motion logs, a study cell file, import CSVs and PNG
// strips of that dataset, a provenance.json and command lines. Usage (from the
// project root, as tools/fuzz runs it): fuzz_make_seeds OUT_DIR; writes OUT_DIR/TARGET/NAME.

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <memory>
#include <span>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "core/rng.h"
#include "fuzz/checkpoint_fuzz.h"
#include "fuzz/dataset_fuzz.h"
#include "fuzz/sexpr_fuzz.h"
#include "gp/operators.h"
#include "gp/sexpr.h"
#include "io/checkpoint.h"
#include "io/dataset_import.h"
#include "io/dataset_io.h"
#include "io/files.h"
#include "io/motion_logs.h"
#include "io/run_folder.h"
#include "io/study_file.h"
#include "io/tables.h"
#include "io/trajectory.h"
#include "tasks/trial.h"
#include "vision/dataset.h"
#include "world/ir_model.h"
#include "world/params.h"

namespace {

namespace fs = std::filesystem;
using namespace evoball;

fs::path out_dir;

void Write(const std::string& target, const std::string& name, const std::string& bytes) {
  fs::create_directories(out_dir / target);
  std::ofstream out(out_dir / target / name, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out) throw std::runtime_error("cannot write " + (out_dir / target / name).string());
}

void Checkpoints() {
  auto run = fuzz::MakeCheckpointRun();
  run->Initialise();
  for (int g = 0; g < 3; ++g) {
    Write("checkpoint", "generation" + std::to_string(run->generation()) + ".state",
          io::EncodeCheckpoint(run->generation(), fuzz::kCheckpointConfig, run->SaveState()));
    run->RunGeneration();
  }
}

void Sexprs() {
  Rng rng(2026);
  for (int c = 0; c < fuzz::kNumSexprLanguages; ++c) {
    const bool classifier = c > tasks::kNumModules;
    for (int option : classifier ? std::vector<int>{0x03, 0x1c, 0x6f} : std::vector<int>{0}) {
      const auto language = fuzz::SexprLanguage(c, static_cast<std::uint8_t>(option));
      for (int depth : {2, 4}) {
        std::string text;
        if (c == fuzz::kClassifierTreeChoice)
          text = gp::ToSexpr(gp::GenerateTree(*language, language->root_type(0), depth, false, rng),
                             *language);
        else
          text = gp::ToSexpr(gp::GenerateIndividual(*language, depth, depth == 2, rng), *language);
        const std::string prefix{static_cast<char>(c), static_cast<char>(option)};
        Write("sexpr",
              "language" + std::to_string(c) + "-" + std::to_string(option) + "-depth" +
                  std::to_string(depth) + ".txt",
              prefix + text);
      }
    }
  }
}

// A deterministic stand-in for the camera (grey levels from the scene's light and a counter).
class StripeRenderer : public vision::FrameRenderer {
 public:
  void Render(const vision::Scene& scene, std::uint64_t seed,
              std::span<const vision::FrameOut> outs) override {
    for (const vision::FrameOut& o : outs)
      for (std::size_t p = 0; p < o.bytes.size(); ++p)
        o.bytes[p] = static_cast<std::uint8_t>(scene.light_level * 80 + (seed + p * 13) % 60);
  }
};

void Dataset() {
  vision::DatasetConfig c;
  c.seed = 3;
  c.pixels = {16};
  c.counts.per_category = {6, 6, 4, 4};
  c.splits.train = 2;
  c.splits.validation = 2;
  const vision::Dataset d = vision::RenderDataset(
      c, vision::MakePlan(c, world::WorldParams()),
      [] { return std::make_unique<StripeRenderer>(); }, 1);
  const fs::path dir = out_dir / "dataset-folder";
  io::WriteDataset(d, dir.string(), "fuzz_make_seeds", true, {});
  std::vector<std::pair<std::string, std::string>> files;
  for (const auto& entry : fs::recursive_directory_iterator(dir))
    if (entry.is_regular_file())
      files.emplace_back(fs::relative(entry.path(), dir).generic_string(),
                         io::ReadFile(entry.path().string()));
  std::sort(files.begin(), files.end());
  Write("dataset", "small.pack", fuzz::Pack(files));
  fs::remove_all(dir);
  // dataset_import: byte 0 even, an import CSV; odd, the labels of the target's two PNG strips.
  Write("dataset_import", "small.csv", std::string(1, '\0') + io::ExportDatasetCsv(d, 16));
  const std::string labels = io::ExportDatasetCsv(d, 16, false);
  std::size_t end = 0;
  for (int line = 0; line < 3; ++line) end = labels.find('\n', end) + 1;
  Write("dataset_import", "two_labels.csv", std::string(1, '\1') + labels.substr(0, end));
  // png: byte 0 the label rows, then strips of each width.
  for (int pixels : {16, 32, 64})
    for (int rows : {1, 3}) {
      std::vector<std::uint8_t> strips(static_cast<std::size_t>(pixels * rows));
      for (std::size_t p = 0; p < strips.size(); ++p)
        strips[p] = static_cast<std::uint8_t>((p * 29) % 256);
      Write("png", "strips" + std::to_string(pixels) + "x" + std::to_string(rows) + ".png",
            std::string(1, static_cast<char>(rows)) + io::StripsPng(strips, pixels));
    }
}

void ProvenanceFiles() {
  io::Provenance p;
  p.version = "0.1.0";
  p.commit = "abc1234";
  p.task = "ball_homing";
  p.seed = 3;
  p.threads = 2;
  p.host = "fuzz";
  p.command_line = {"evoball", "evolve", "configs/ball_homing.yaml", "--seed", "3"};
  p.start_time = "2026-12-13T09:49:22Z";
  p.status = "interrupted";
  p.resumed_at = {"2026-12-13T10:00:00Z"};
  p.resume_command_lines = {{"evoball", "evolve", "--resume", "runs/h"}};
  p.randomise = {"bullet.ball_floor_friction ~ uniform(0.2, 0.6)"};
  p.inputs = {{"tables.ir_wall", "data/ir_wall.txt", "0123456789abcdef"}};
  Write("provenance", "interrupted.json", io::ProvenanceJson(p));
  p.end_time = "2026-12-13T10:30:00Z";
  p.status = "finished";
  p.randomise.clear();
  p.inputs.clear();
  Write("provenance", "finished.json", io::ProvenanceJson(p));
}

// argv after "evoball", one argument per line: the commands of docs/cli.md.
void CommandLines() {
  const std::vector<std::pair<std::string, std::string>> lines = {
      {"evolve",
       "evolve\nconfigs/ball_homing.yaml\n--seed\n3\n--threads\n2\n--out\nruns/h\n--force"},
      {"evolve_set", "evolve\nconfigs/bench/multiplexer6.yaml\n--set\ngp.population=500\n-q"},
      {"resume", "evolve\n--resume\nruns/h\n--threads\n1"},
      {"eval", "eval\nruns/h/best.sexpr\n--config\nruns/h/config.yaml\n--seed\n4"},
      {"render", "render\n--pose\n0.4,0.35,90\n--spin-dps\n30\n--out\nstrip.png"},
      {"dataset", "dataset\nconfigs/datasets/default.yaml\n--out\ndata/ds\n--threads\n2"},
      {"import", "dataset\nimport\n--csv\nstrips.csv\n--out\nds\n--seed\n5"},
      {"sensor", "sensor\ncharacterise\nball_detector\n--bins\n8\n--alpha\n0.05"},
      {"study", "study\nconfigs/studies/homing_transfer.yaml\n--out\nstudy\n--resume"},
      {"sweep", "sweep\nsweep.yaml\n--out\nsweeps/s"},
      {"bench", "bench\ngp\n--repetitions\n5"},
      {"version", "--version"},
      {"help", "evolve\n--help"},
  };
  for (const auto& [name, text] : lines) Write("cli", name + ".txt", text);
}

void Trajectories() {
  std::vector<tasks::TrialRecord> records(2);
  for (int t = 0; t < 2; ++t) {
    records[t].trial = t;
    records[t].seed = 77 + t;
    for (int s = 0; s < 3; ++s) {
      tasks::TrajectoryPoint p;
      p.step = s;
      p.robot = {0.1 + 0.01 * s, 0.2, 0.3 * s};
      p.ball = {0.4, 0.3 - 0.01 * s};
      p.ir[s] = 0.5;
      p.command = {s, 7 - s};
      p.fitness = 0.1 * s;
      records[t].points.push_back(p);
    }
  }
  io::TrajectoryMeta meta;
  meta.task = "ball_homing";
  meta.backend = "lut";
  meta.controller = "best of run";
  meta.seed = 5;
  meta.steps = 3;
  meta.fitness = 0.25;
  Write("trajectory", "two_trials.csv", io::FormatTrajectoryCsv(records, meta));
  Write("trajectory", "two_trials.json",
        io::FormatTrajectoryJson(records, tasks::Task::kHoming, meta, true));
}

void MotionLogs() {
  std::vector<sim::OdometryLogRow> odometry;
  for (int i = 0; i < 6; ++i) {
    sim::OdometryLogRow r;
    r.t_s = 0.2 * i;
    r.pose = {0.3 + 0.01 * i, 0.25, 0.05 * i};
    r.left = i < 5 ? i : -1;
    r.right = i < 5 ? 7 - i : -1;
    odometry.push_back(r);
  }
  Write("motion_logs", "odometry_log.csv", io::FormatOdometryLog(odometry));
  std::vector<sim::BallLogRow> ball;
  for (int run = 0; run < 2; ++run)
    for (int i = 0; i < 4; ++i) {
      sim::BallLogRow r;
      r.run = run;
      r.run_name = "roll" + std::to_string(run);
      r.t_s = 0.04 * i;
      r.position = {0.2 + 0.02 * i, 0.3 + 0.01 * run};
      ball.push_back(r);
    }
  Write("motion_logs", "ball_log.csv", io::FormatBallLog(ball));
}

// Small tables of each format (the shipped IR tables are hundreds of kilobytes: slow to mutate).
void Tables() {
  world::IrObjectTable ir;
  ir.num_distances = 3;
  ir.num_angles = 4;
  ir.readings.resize(3 * 4 * world::kNumIr);
  for (std::size_t i = 0; i < ir.readings.size(); ++i)
    ir.readings[i] = static_cast<float>((i * 7) % 11) / 10.0f;
  Write("tables", "small_ir.txt", io::FormatIrObjectTable(ir, "ball", "fuzz seed"));
  world::IrNoiseTable noise;
  noise.sd_by_bucket = {0.01f, 0.02f, 0.05f, 0.01f};
  Write("tables", "small_noise.txt", io::FormatIrNoiseTable(noise, "fuzz seed"));
}

void StudyCell() {
  const io::StudyPlan plan = io::ReadStudyPlan("configs/studies/homing_transfer.yaml");
  std::vector<io::StudyTrial> trials(2);
  for (int t = 0; t < 2; ++t) {
    trials[t].trial = t;
    trials[t].seed = 90 + t;
    trials[t].values.assign(plan.metrics.size(), 0.5 + t);
  }
  Write("study", "cell0.csv",
        io::StudyTrialsHeader(plan) + io::FormatStudyTrialRows(plan, 0, trials));
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: fuzz_make_seeds OUT_DIR\n");
    return 2;
  }
  out_dir = argv[1];
  try {
    Checkpoints();
    Sexprs();
    Dataset();
    Tables();
    Trajectories();
    MotionLogs();
    StudyCell();
    ProvenanceFiles();
    CommandLines();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fuzz_make_seeds: %s\n", e.what());
    return 1;
  }
  return 0;
}
