// `evoball sensor train CONFIG --dataset DIR --out DIR`: evolves a virtual sensor (thesis 6.3,
// 7.1) and writes the sensor file with its training report. `evoball sensor characterise SENSOR
// --dataset DIR --out FILE`: characterises a sensor on the test set (thesis 7.2) and writes the
// table the lut backend reads. `evoball sensor blur-response DETECTOR --dataset-config FILE
// --out FILE.csv`: the detector's miss rate against turn rate and light level under motion blur
// (thesis 8.6.1). Formats: docs/vision.md.

#include <fmt/core.h>
#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "cli/build_info.h"
#include "cli/command.h"
#include "config/dataset_config.h"
#include "config/project_path.h"
#include "config/render_config.h"
#include "core/error.h"
#include "core/thread_pool.h"
#include "io/dataset_io.h"
#include "io/files.h"
#include "io/sensor_file.h"
#include "io/sensor_tables.h"
#include "render/factory.h"
#include "vision/blur_response.h"
#include "vision/characterise.h"
#include "vision/train.h"

namespace evoball::cli {
namespace {

struct TrainOptions {
  std::string config;
  std::string dataset;
  std::string out;
  std::vector<std::string> sets;
  std::optional<std::uint64_t> seed;
  int threads = 1;
};

std::string HistoryCsv(const vision::TrainResult& r) {
  std::string s = "generation,train_best,train_mean,validation,mean_size,seconds\n";
  for (const auto& g : r.history)
    s += fmt::format("{},{},{},{},{},{:.3f}\n", g.generation, g.train_best, g.train_mean,
                     g.validation, g.mean_size, g.seconds);
  return s;
}

nlohmann::ordered_json Report(const vision::TrainConfig& c, const vision::TrainResult& r) {
  nlohmann::ordered_json j;
  const vision::SensorProvenance& p = r.sensor.provenance;
  j["sensor"] = vision::SensorKindName(c.kind);
  j["name"] = c.name;
  j["pixels"] = c.language.pixels;
  j["language"] = {{"with_minmax", c.language.with_minmax},
                   {"with_edge1", c.language.with_edge1},
                   {"with_edge2", c.language.with_edge2},
                   {"minmax_index", c.language.minmax_index},
                   {"pixel_terminals", c.language.pixel_terminals}};
  j["seed"] = c.seed;
  j["population"] = c.gp.population;
  j["train_images"] = r.train_images;
  j["validation_images"] = r.validation_images;
  j["generation_chosen"] = p.generation;
  j["generations_run"] = p.generations_run;
  j["train_fitness"] = p.train_fitness;
  j["validation_fitness"] = p.validation_fitness;
  j["validation_before_anomalous_removal"] = r.first_validation;
  j["gp_seconds"] = r.seconds;
  if (vision::IsDetector(c.kind)) {
    for (int k = 0; k < vision::kNumCategories; ++k) {
      const auto name = std::string(vision::CategoryName(static_cast<vision::Category>(k)));
      j["validation_by_category"][name] = {
          {"images", r.validation_count[static_cast<std::size_t>(k)]},
          {"accuracy", r.validation_by_category[static_cast<std::size_t>(k)]}};
    }
    j["anomalous"]["checked"] = r.anomalous.checked;
    j["anomalous"]["share"] = c.anomalous_share;
    j["anomalous"]["removed"] = c.remove_anomalous;
    j["anomalous"]["images"] = r.anomalous.images;
    for (int k = 0; k < vision::kNumCategories; ++k)
      j["anomalous"]["per_category"]
       [std::string(vision::CategoryName(static_cast<vision::Category>(k)))] =
           r.anomalous.per_category[static_cast<std::size_t>(k)];
  }
  for (std::size_t k = 0; k < r.report_scores.size(); ++k) {
    const vision::SplitScore& s = r.report_scores[k];
    nlohmann::ordered_json e = {{"images", s.images}, {"score", s.score}};
    if (vision::IsDetector(c.kind))
      for (int q = 0; q < vision::kNumCategories; ++q)
        e["by_category"][std::string(vision::CategoryName(static_cast<vision::Category>(q)))] = {
            {"images", s.count[static_cast<std::size_t>(q)]},
            {"accuracy", s.by_category[static_cast<std::size_t>(q)]}};
    for (const auto& b : r.baselines)
      if (k < b.extra_scores.size()) e["baselines"][b.method] = b.extra_scores[k];
    j["report_splits"][s.split] = e;
  }
  for (const auto& b : r.baselines)
    j["baselines"][b.method] = {
        {"train", b.train_score}, {"validation", b.validation_score}, {"seconds", b.seconds}};
  return j;
}

int RunTrain(const TrainOptions& o) {
  CheckThreadCount(o.threads, "--threads");
  std::vector<std::string> sets = o.sets;
  if (o.seed) sets.push_back(fmt::format("seed={}", *o.seed));
  const vision::TrainConfig config = io::LoadTrainConfig(o.config, sets);
  const vision::Dataset dataset = io::ReadDataset(o.dataset);
  if (config.kind == vision::SensorKind::kBallPosition && !dataset.HasLabel("ball_position"))
    throw InputError(o.dataset, 0, "ball_position",
                     "the imported labels have no ball_position column: a position sensor "
                     "cannot be trained on them");
  ThreadPool pool(o.threads);
  vision::TrainResult result = vision::TrainSensor(config, dataset, &pool);
  vision::SensorProvenance& p = result.sensor.provenance;
  p.dataset = o.dataset;
  p.dataset_hash = io::DatasetHash(o.dataset);
  p.config = o.config;
  p.generator = fmt::format("evoball {} ({})", BuildVersion(), BuildCommit());
  io::EnsureDirectory(o.out);
  const std::string base = o.out + "/" + config.name;
  io::WriteSensor(base + ".yaml", result.sensor);
  io::WriteFileAtomic(base + ".history.csv", HistoryCsv(result));
  io::WriteFileAtomic(base + ".report.json", Report(config, result).dump(2) + "\n");

  const char* unit = vision::IsDetector(config.kind) ? "proportion correct" : "rank correlation";
  fmt::print("{} ({} pixels, seed {}): {} training and {} validation images\n", config.name,
             config.language.pixels, config.seed, result.train_images, result.validation_images);
  fmt::print(
      "  GP: validation {:.4f} ({}), training {:.4f}, chosen at generation {} of {} "
      "({:.1f} s)\n",
      p.validation_fitness, unit, p.train_fitness, p.generation, p.generations_run, result.seconds);
  if (vision::IsDetector(config.kind)) {
    fmt::print("  validation by category:");
    for (int k = 0; k < vision::kNumCategories; ++k)
      if (result.validation_count[static_cast<std::size_t>(k)] > 0)
        fmt::print(" {} {:.3f} ({})", vision::CategoryName(static_cast<vision::Category>(k)),
                   result.validation_by_category[static_cast<std::size_t>(k)],
                   result.validation_count[static_cast<std::size_t>(k)]);
    fmt::print(
        "\n  anomalous training images (misclassified by >= {:.0f}% of the final "
        "population): {} of {}{}\n",
        100 * config.anomalous_share, result.anomalous.images.size(), result.anomalous.checked,
        config.remove_anomalous
            ? fmt::format(" (removed; validation before removal {:.4f})", result.first_validation)
            : "");
  }
  for (const auto& b : result.baselines)
    fmt::print("  baseline {}: validation {:.4f}, training {:.4f} ({:.2f} s)\n", b.method,
               b.validation_score, b.train_score, b.seconds);
  for (std::size_t k = 0; k < result.report_scores.size(); ++k) {
    const vision::SplitScore& s = result.report_scores[k];
    fmt::print("  on split '{}' ({} images): GP {:.4f}", s.split, s.images, s.score);
    for (const auto& b : result.baselines)
      if (k < b.extra_scores.size()) fmt::print(", {} {:.4f}", b.method, b.extra_scores[k]);
    fmt::print("\n");
  }
  fmt::print("wrote {}.yaml\n", base);
  return 0;
}

struct CharacteriseOptions {
  std::string sensor;
  std::string dataset;
  std::string out;
  std::string split = "test";
  double alpha = 0.01;
  int bins = 5;
  int min_bucket = 10;
};

/// The largest --bins and --min-bucket of `sensor characterise`.
constexpr int kMaxBins = 1000;
constexpr int kMaxMinBucket = 1000000;

int RunCharacterise(const CharacteriseOptions& o) {
  if (!(o.alpha > 0.0 && o.alpha < 1.0))
    throw InputError("", 0, "--alpha",
                     fmt::format("the significance level must be in (0, 1), got {}", o.alpha));
  if (o.bins < 2 || o.bins > kMaxBins)
    throw InputError("", 0, "--bins",
                     fmt::format("buckets per factor must be in 2..{} (one bucket cannot show a "
                                 "factor's effect), got {}",
                                 kMaxBins, o.bins));
  if (o.min_bucket < 1 || o.min_bucket > kMaxMinBucket)
    throw InputError("", 0, "--min-bucket",
                     fmt::format("the fewest images per bucket must be in 1..{}, got {}",
                                 kMaxMinBucket, o.min_bucket));
  const vision::Sensor sensor = io::LoadSensor(o.sensor);
  const vision::Dataset dataset = io::ReadDataset(o.dataset);
  if (dataset.ResolutionIndex(sensor.pixels()) < 0)
    throw InputError(o.dataset, 0, "pixels",
                     fmt::format("the dataset has no {}-pixel images for sensor '{}'",
                                 sensor.pixels(), sensor.name));
  vision::CharacteriseOptions options;
  options.split = o.split;
  options.alpha = o.alpha;
  options.bins = o.bins;
  options.min_bucket = o.min_bucket;
  const vision::Characterisation c = vision::Characterise(sensor, dataset, options);
  const std::string provenance = fmt::format(
      "evoball sensor characterise: sensor {} ({}), dataset {} (hash {}), split {}, "
      "{} images, one-way ANOVA per factor within each class at p = {}",
      sensor.name, io::ResolveSensorPath(o.sensor), o.dataset, io::DatasetHash(o.dataset), o.split,
      c.images, o.alpha);
  if (vision::IsDetector(sensor.kind)) {
    world::DetectorCharacterisation table = c.detector;
    table.provenance = provenance;
    io::WriteDetectorTable(o.out, table, vision::SensorKindName(sensor.kind));
  } else {
    world::PositionCharacterisation table = c.position;
    table.provenance = provenance;
    io::WritePositionTable(o.out, table);
  }
  io::WriteFileAtomic(o.out + ".analysis.csv", vision::AnalysisCsv(c));
  fmt::print("{}: {} test images, overall {} {:.4f}\n", sensor.name, c.images,
             vision::IsDetector(sensor.kind) ? "accuracy" : "rank correlation", c.overall);
  int tables[3] = {0, 0, 0};
  for (const auto& cl : c.classes) ++tables[cl.factors.size()];
  fmt::print("  classes: {} zero-, {} one- and {} two-dimensional tables\n", tables[0], tables[1],
             tables[2]);
  if (!c.limits.empty()) fmt::print("  note: {}\n", c.limits);
  fmt::print("wrote {} and {}.analysis.csv\n", o.out, o.out);
  return 0;
}

struct BlurResponseOptions {
  std::string sensor;
  std::string dataset_config;
  std::vector<std::string> sets;
  std::string split = "test";
  std::vector<double> spin_dps{0, 45, 90, 135, 180, 270, 360};
  std::vector<double> light{1.0};
  int frames = 0;
  int bootstrap = 2000;
  std::uint64_t seed = 1;
  std::string appearance = config::kDefaultAppearancePath;
  int threads = 1;
  std::string out;
};

/// The most turn rate `sensor blur-response` takes, degrees/s (ten revolutions a second).
constexpr double kMaxBlurSpinDps = 3600.0;

std::string RateColumns(const vision::RateEstimate& e) {
  return fmt::format("{},{},{},{},{},{},{},{}", e.frames, e.events, e.rate, e.wilson_lo,
                     e.wilson_hi, e.cluster_lo, e.cluster_hi, e.clusters);
}

int RunBlurResponse(const BlurResponseOptions& o) {
  CheckThreadCount(o.threads, "--threads");
  for (double s : o.spin_dps)
    if (!(s >= 0.0 && s <= kMaxBlurSpinDps))
      throw InputError(
          "", 0, "--spin-dps",
          fmt::format("turn rates must be in [0, {}] degrees/s, got {}", kMaxBlurSpinDps, s));
  for (double l : o.light)
    if (!(l > 0.0 && l <= 10.0))
      throw InputError("", 0, "--light", fmt::format("light levels must be in (0, 10], got {}", l));
  if (o.frames < 0)
    throw InputError("", 0, "--frames", fmt::format("must not be negative, got {}", o.frames));
  if (o.bootstrap < 100)
    throw InputError("", 0, "--bootstrap",
                     fmt::format("at least 100 replicates, got {}", o.bootstrap));
  const vision::Sensor sensor = io::LoadSensor(o.sensor);
  if (!vision::IsDetector(sensor.kind))
    throw InputError(io::ResolveSensorPath(o.sensor), 0, "sensor",
                     fmt::format("'{}' is a {}, not a detector", sensor.name,
                                 vision::SensorKindName(sensor.kind)));
  const vision::DatasetConfig config = config::LoadDatasetConfig(o.dataset_config, o.sets);
  world::WorldParams world;
  world.robot = config.robot;
  if (world.robot.camera_pixels % sensor.pixels() != 0)
    throw InputError(o.dataset_config, 0, "camera.pixels",
                     fmt::format("the camera's {} pixels cannot be sub-sampled to the sensor's {}",
                                 world.robot.camera_pixels, sensor.pixels()));
  const render::SceneAppearance appearance =
      config::LoadAppearance(config::ResolveProjectPath(o.appearance));
  const vision::Plan plan = vision::MakePlan(config, world);
  const vision::Split* split = nullptr;
  for (const vision::Split& s : plan.splits)
    if (s.name == o.split) split = &s;
  if (split == nullptr)
    throw InputError("", 0, "--split", fmt::format("no split '{}' in the plan", o.split));
  // every k-th image of the split, so that at most --frames are rendered.
  const std::size_t all = split->indices.size();
  const std::size_t step =
      o.frames > 0 ? std::max<std::size_t>(1, (all + static_cast<std::size_t>(o.frames) - 1) /
                                                  static_cast<std::size_t>(o.frames))
                   : 1;
  std::vector<vision::ImageRecord> frames;
  for (std::size_t i = 0; i < all; i += step)
    frames.push_back(plan.records[static_cast<std::size_t>(split->indices[i])]);
  render::CameraParams camera = config.camera;
  camera.output_pixels = world.robot.camera_pixels;
  vision::BlurResponseOptions options;
  options.spin_dps = o.spin_dps;
  options.light_levels = o.light;
  options.frame_seed = config.seed;
  options.bootstrap_seed = o.seed;
  options.bootstrap = o.bootstrap;
  ThreadPool pool(o.threads);
  const std::vector<vision::BlurResponseCell> cells = vision::MeasureBlurResponse(
      sensor, frames, world, [&] { return render::MakeLineCamera(camera, world, appearance); },
      options, &pool);
  std::string csv =
      "light_level,spin_dps,mean_integration_s,mean_subframes,in_view_frames,misses,miss_rate,"
      "miss_wilson_lo,miss_wilson_hi,miss_cluster_lo,miss_cluster_hi,in_view_placements,"
      "out_of_view_frames,false_alarms,false_alarm_rate,false_alarm_wilson_lo,"
      "false_alarm_wilson_hi,false_alarm_cluster_lo,false_alarm_cluster_hi,"
      "out_of_view_placements\n";
  for (const vision::BlurResponseCell& c : cells)
    csv += fmt::format("{},{},{},{},{},{}\n", c.light_level, c.spin_dps, c.mean_integration_s,
                       c.mean_subframes, RateColumns(c.miss), RateColumns(c.false_alarm));
  io::WriteFileAtomic(o.out, csv);
  fmt::print(
      "{} ({}): {} frames of split '{}' ({} with the object in view), bootstrap over "
      "placements\n",
      sensor.name, io::ResolveSensorPath(o.sensor), frames.size(), o.split,
      cells.front().miss.frames);
  fmt::print("{:>6} {:>8} {:>9} {:>6} {:>24} {:>24}\n", "light", "deg/s", "t_int s", "subfr",
             "miss rate [95% cluster]", "false alarms [95%]");
  for (const vision::BlurResponseCell& c : cells)
    fmt::print(
        "{:>6.2f} {:>8.0f} {:>9.4f} {:>6.1f} {:>8.3f} [{:.3f}, {:.3f}] {:>8.3f} [{:.3f}, "
        "{:.3f}]\n",
        c.light_level, c.spin_dps, c.mean_integration_s, c.mean_subframes, c.miss.rate,
        c.miss.cluster_lo, c.miss.cluster_hi, c.false_alarm.rate, c.false_alarm.cluster_lo,
        c.false_alarm.cluster_hi);
  fmt::print("wrote {}\n", o.out);
  return 0;
}

EVOBALL_REGISTER_COMMAND(61, [](CLI::App& app, int* exit_status) {
  CLI::App* group = GetOrAddGroup(app, "sensor", "Virtual sensors: train and characterise");
  {
    auto opts = std::make_shared<TrainOptions>();
    CLI::App* sub = group->add_subcommand("train", "Evolve a virtual sensor on a dataset");
    sub->add_option("CONFIG", opts->config, "Sensor config (configs/sensors/*.yaml)")->required();
    sub->add_option("--dataset,-d", opts->dataset, "Dataset folder (evoball dataset)")->required();
    sub->add_option("--out,-o", opts->out, "Output folder for the sensor file and report")
        ->check(NonEmptyPath())
        ->required();
    sub->add_option("--seed", opts->seed, "GP run seed (overrides the config's)")
        ->check(Unsigned64());
    sub->add_option("--threads,-j", opts->threads, "Threads (results do not depend on it)");
    sub->add_option("--set", opts->sets, "Config override key=value (repeatable)");
    sub->final_callback([opts, exit_status] { *exit_status = RunTrain(*opts); });
  }
  {
    auto opts = std::make_shared<CharacteriseOptions>();
    CLI::App* sub = group->add_subcommand(
        "characterise", "Characterise a sensor on a dataset's test set for the lut backend");
    sub->add_option("SENSOR", opts->sensor, "Sensor file or name (data/sensors/trained/)")
        ->required();
    sub->add_option("--dataset,-d", opts->dataset, "Dataset folder")->required();
    sub->add_option("--out,-o", opts->out, "Output table file (YAML)")
        ->check(NonEmptyPath())
        ->required();
    sub->add_option("--split", opts->split, "Split to characterise on");
    sub->add_option("--alpha", opts->alpha, "Significance level of the ANOVA");
    sub->add_option("--bins", opts->bins, "Buckets per factor");
    sub->add_option("--min-bucket", opts->min_bucket, "Fewest images per bucket");
    sub->final_callback([opts, exit_status] { *exit_status = RunCharacterise(*opts); });
  }
  {
    auto opts = std::make_shared<BlurResponseOptions>();
    CLI::App* sub = group->add_subcommand(
        "blur-response",
        "A detector's miss rate against turn rate and light level under motion blur, on the "
        "re-rendered frames of a dataset config's split");
    sub->add_option("SENSOR", opts->sensor, "Detector file or name (data/sensors/trained/)")
        ->required();
    sub->add_option("--dataset-config", opts->dataset_config,
                    "Dataset config whose planned scenes are rendered (configs/datasets/)")
        ->required();
    sub->add_option("--set", opts->sets, "Dataset config override key=value (repeatable)");
    sub->add_option("--split", opts->split, "Split of the plan whose frames are rendered");
    sub->add_option("--spin-dps", opts->spin_dps, "Turn rates on the spot, degrees/s")
        ->delimiter(',');
    sub->add_option("--light", opts->light, "Light levels (1 = the normal room)")->delimiter(',');
    sub->add_option("--frames", opts->frames,
                    "At most this many frames, evenly spaced over the split (0: all)");
    sub->add_option("--bootstrap", opts->bootstrap, "Cluster-bootstrap replicates");
    sub->add_option("--seed", opts->seed, "Bootstrap seed")->check(Unsigned64());
    sub->add_option("--appearance", opts->appearance, "Scene reflectances");
    sub->add_option("--threads,-j", opts->threads, "Threads (results do not depend on it)");
    sub->add_option("--out,-o", opts->out, "Output CSV file")->check(NonEmptyPath())->required();
    sub->final_callback([opts, exit_status] { *exit_status = RunBlurResponse(*opts); });
  }
});

}  // namespace
}  // namespace evoball::cli
