#include "vision/train.h"

#include <fmt/core.h>
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "core/error.h"
#include "core/statistics.h"
#include "gp/evolution.h"
#include "vision/image_batch.h"

namespace evoball::vision {
namespace {

// A training or validation set as a struct-of-arrays batch with targets.
struct Batch {
  gp::ImageBatch images;
  std::vector<double> targets;
  std::vector<int> indices;
};

int Resolution(const Dataset& dataset, const TrainConfig& config) {
  const int r = dataset.ResolutionIndex(config.language.pixels);
  if (r < 0)
    throw InputError("", 0, "language.pixels",
                     fmt::format("the dataset has no {}-pixel images (it has {})",
                                 config.language.pixels, fmt::join(dataset.pixels, ", ")));
  return r;
}

Batch MakeBatch(const Dataset& dataset, const TrainConfig& config, const SensorData& data) {
  Batch b;
  b.indices = data.indices;
  b.targets = data.targets;
  b.images = PackImages(dataset, Resolution(dataset, config), data.indices, config.intensity_scale);
  return b;
}

// Scores trees on one batch; one Scratch per worker so evaluation never allocates after the
// first call.
class Scorer {
 public:
  Scorer(const Batch& batch, SensorKind kind, int workers)
      : batch_(batch), kind_(kind), scratch_(static_cast<std::size_t>(std::max(workers, 1))) {
    target_ranks_ = TieAveragedRanks(batch.targets);
  }

  double Score(const gp::Tree& tree, int worker) {
    Scratch& s = scratch_[static_cast<std::size_t>(worker)];
    const std::size_t n = batch_.targets.size();
    if (n == 0) return 0.0;
    s.out.resize(static_cast<std::size_t>(batch_.images.stride));
    gp::EvaluateClassifierBatch(tree, batch_.images, s.out.data(), s.workspace);
    if (IsDetector(kind_)) {
      int correct = 0;
      for (std::size_t i = 0; i < n; ++i)
        correct += (s.out[i] > 0.0f) == (batch_.targets[i] > 0.5) ? 1 : 0;
      return static_cast<double>(correct) / static_cast<double>(n);
    }
    s.raw.resize(n);
    s.ranks.resize(n);
    s.order.resize(n);
    for (std::size_t i = 0; i < n; ++i) s.raw[i] = std::isnan(s.out[i]) ? 0.0 : s.out[i];
    TieAveragedRanks(s.raw, s.ranks, s.order);
    // A monotone decreasing output is as good as an increasing one (section 6.3).
    return std::abs(PearsonR(s.ranks, target_ranks_));
  }

  // Which images a tree gets wrong (detectors), into wrong (size n).
  void Wrong(const gp::Tree& tree, std::vector<int>* wrong) {
    Scratch& s = scratch_[0];
    s.out.resize(static_cast<std::size_t>(batch_.images.stride));
    gp::EvaluateClassifierBatch(tree, batch_.images, s.out.data(), s.workspace);
    for (std::size_t i = 0; i < batch_.targets.size(); ++i)
      (*wrong)[i] += (s.out[i] > 0.0f) == (batch_.targets[i] > 0.5) ? 0 : 1;
  }

 private:
  struct Scratch {
    gp::ClassifierWorkspace workspace;
    std::vector<float> out;
    std::vector<double> raw, ranks;
    std::vector<std::size_t> order;
  };
  const Batch& batch_;
  SensorKind kind_;
  std::vector<Scratch> scratch_;
  std::vector<double> target_ranks_;
};

struct RunOutcome {
  gp::Individual chosen;
  int chosen_generation = 0;
  double validation = -1.0;
  int generations_run = 0;
  std::vector<TrainGeneration> history;
  std::vector<gp::Individual> final_population;
};

RunOutcome Evolve(const TrainConfig& config, std::shared_ptr<const gp::PrimitiveSet> language,
                  const Batch& train, const Batch& validation, ThreadPool* pool) {
  const int workers = pool ? pool->size() : 1;
  Scorer train_scorer(train, config.kind, workers);
  Scorer validation_scorer(validation, config.kind, 1);
  gp::FitnessFn fitness = [&train_scorer](const gp::Individual& ind, const gp::EvalContext& ctx) {
    return train_scorer.Score(ind.trees[0], ctx.worker);
  };
  gp::Evolution evo(config.gp, language, fitness, pool, config.seed);
  RunOutcome out;
  auto track = [&] {
    const gp::Individual* best = nullptr;
    for (int k = 0; k < evo.num_islands(); ++k)
      for (const gp::Individual& ind : evo.Population(k))
        if (best == nullptr || ind.fitness > best->fitness) best = &ind;
    const gp::GenerationStats& st = evo.Stats().back();
    TrainGeneration g;
    g.generation = evo.generation();
    g.train_best = st.best;
    g.train_mean = st.mean;
    g.mean_size = st.mean_size;
    g.seconds = st.seconds;
    g.validation = validation_scorer.Score(best->trees[0], 0);
    out.history.push_back(g);
    if (g.validation > out.validation) {
      out.validation = g.validation;
      out.chosen = *best;
      out.chosen_generation = g.generation;
    }
  };
  evo.Initialise();
  track();
  while (!evo.Done()) {
    evo.RunGeneration();
    track();
    if (config.patience > 0 && evo.generation() - out.chosen_generation >= config.patience) break;
  }
  out.generations_run = evo.generation();
  for (int k = 0; k < evo.num_islands(); ++k)
    for (const gp::Individual& ind : evo.Population(k)) out.final_population.push_back(ind);
  return out;
}

BaselineData MakeBaselineData(const Dataset& dataset, const TrainConfig& config,
                              const SensorData& train, const SensorData& validation,
                              const std::vector<SensorData>& extra) {
  const int r = Resolution(dataset, config);
  BaselineData d;
  d.features = config.language.pixels;
  auto fill = [&](const SensorData& s, std::vector<float>* x, std::vector<double>* y) {
    for (int i : s.indices)
      for (std::uint8_t v : dataset.Image(r, i)) x->push_back(static_cast<float>(v) / 255.0f);
    *y = s.targets;
  };
  fill(train, &d.train, &d.train_y);
  fill(validation, &d.validation, &d.validation_y);
  for (const SensorData& e : extra) {
    d.extra.emplace_back();
    d.extra_y.emplace_back();
    fill(e, &d.extra.back(), &d.extra_y.back());
  }
  return d;
}

}  // namespace

SensorData SelectSensorData(const Dataset& dataset, const TrainConfig& config,
                            const std::string& split) {
  Resolution(dataset, config);
  const Split* s = dataset.FindSplit(split);
  if (s == nullptr)
    throw InputError("", 0, "split", fmt::format("the dataset has no split '{}'", split));
  SensorData d;
  for (int i : s->indices) {
    const ImageRecord& r = dataset.records[static_cast<std::size_t>(i)];
    switch (config.kind) {
      case SensorKind::kBallDetector:
        d.indices.push_back(i);
        d.targets.push_back(r.ball_present ? 1.0 : 0.0);
        break;
      case SensorKind::kGoalDetector:
        d.indices.push_back(i);
        d.targets.push_back(r.goal_present ? 1.0 : 0.0);
        break;
      case SensorKind::kBallPosition:
        if (!r.ball_present || (config.position_ball_only && r.goal_present)) break;
        d.indices.push_back(i);
        d.targets.push_back(r.ball_position);
        break;
    }
  }
  if (d.indices.empty())
    throw InputError(
        "", 0, "split",
        fmt::format("split '{}' has no images for a {}", split, SensorKindName(config.kind)));
  if (IsDetector(config.kind)) {
    int positives = 0;
    for (double t : d.targets) positives += t > 0.5 ? 1 : 0;
    if (positives == 0 || positives == static_cast<int>(d.targets.size()))
      throw InputError(
          "", 0, "split",
          fmt::format("split '{}' has only {} images for the {}", split,
                      positives == 0 ? "negative" : "positive", SensorKindName(config.kind)));
  }
  return d;
}

double ScoreSensor(const Sensor& sensor, const Dataset& dataset, const SensorData& data) {
  const int r = dataset.ResolutionIndex(sensor.pixels());
  EVOBALL_CHECK(r >= 0, "dataset lacks the sensor's resolution");
  std::vector<double> raw;
  raw.reserve(data.indices.size());
  for (int i : data.indices) raw.push_back(sensor.Raw(dataset.Image(r, i)));
  if (!IsDetector(sensor.kind)) {
    for (double& v : raw)
      if (std::isnan(v)) v = 0.0;
    return std::abs(SpearmanRho(raw, data.targets));
  }
  int correct = 0;
  for (std::size_t k = 0; k < raw.size(); ++k)
    correct += (raw[k] > 0.0) == (data.targets[k] > 0.5) ? 1 : 0;
  return raw.empty() ? 0.0 : static_cast<double>(correct) / static_cast<double>(raw.size());
}

SplitScore ScoreSensorOnSplit(const Sensor& sensor, const Dataset& dataset,
                              const TrainConfig& config, const std::string& split) {
  const SensorData data = SelectSensorData(dataset, config, split);
  SplitScore out;
  out.split = split;
  out.images = static_cast<int>(data.indices.size());
  out.score = ScoreSensor(sensor, dataset, data);
  if (IsDetector(sensor.kind)) {
    const int r = dataset.ResolutionIndex(sensor.pixels());
    EVOBALL_CHECK(r >= 0, "dataset lacks the sensor's resolution");
    std::array<int, kNumCategories> correct{};
    for (std::size_t k = 0; k < data.indices.size(); ++k) {
      const int i = data.indices[k];
      const auto c =
          static_cast<std::size_t>(dataset.records[static_cast<std::size_t>(i)].category);
      ++out.count[c];
      correct[c] += (sensor.Raw(dataset.Image(r, i)) > 0.0) == (data.targets[k] > 0.5);
    }
    for (std::size_t c = 0; c < out.count.size(); ++c)
      out.by_category[c] = out.count[c] > 0 ? static_cast<double>(correct[c]) / out.count[c] : 0.0;
  }
  return out;
}

TrainResult TrainSensor(const TrainConfig& config, const Dataset& dataset, ThreadPool* pool) {
  config.gp.Validate();
  const auto t0 = std::chrono::steady_clock::now();
  const SensorData train_data = SelectSensorData(dataset, config, config.train_split);
  const SensorData validation_data = SelectSensorData(dataset, config, config.validation_split);
  std::vector<SensorData> report_data;
  for (const std::string& split : config.report_splits)
    report_data.push_back(SelectSensorData(dataset, config, split));
  std::shared_ptr<const gp::PrimitiveSet> language = gp::MakeClassifierLanguage(config.language);
  const Batch validation = MakeBatch(dataset, config, validation_data);
  Batch train = MakeBatch(dataset, config, train_data);

  TrainResult result;
  RunOutcome run = Evolve(config, language, train, validation, pool);
  result.first_validation = run.validation;

  // Section 7.1.1: images the final population mostly gets wrong.
  if (IsDetector(config.kind)) {
    Scorer scorer(train, config.kind, 1);
    std::vector<int> wrong(train.targets.size(), 0);
    for (const gp::Individual& ind : run.final_population) scorer.Wrong(ind.trees[0], &wrong);
    const double pop = static_cast<double>(run.final_population.size());
    result.anomalous.checked = static_cast<int>(wrong.size());
    for (std::size_t i = 0; i < wrong.size(); ++i)
      if (wrong[i] >= config.anomalous_share * pop) {
        const int index = train.indices[i];
        result.anomalous.images.push_back(index);
        ++result.anomalous.per_category[static_cast<std::size_t>(
            dataset.records[static_cast<std::size_t>(index)].category)];
      }
    if (config.remove_anomalous && !result.anomalous.images.empty()) {
      SensorData cleaned;
      for (std::size_t i = 0; i < train_data.indices.size(); ++i)
        if (!std::binary_search(result.anomalous.images.begin(), result.anomalous.images.end(),
                                train_data.indices[i])) {
          cleaned.indices.push_back(train_data.indices[i]);
          cleaned.targets.push_back(train_data.targets[i]);
        }
      train = MakeBatch(dataset, config, cleaned);
      run = Evolve(config, language, train, validation, pool);
    }
  }
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  result.history = run.history;
  result.train_images = static_cast<int>(train.targets.size());
  result.validation_images = static_cast<int>(validation.targets.size());

  Sensor& s = result.sensor;
  s.name = config.name;
  s.kind = config.kind;
  s.language = config.language;
  s.primitives = language;
  s.tree = run.chosen.trees[0];
  s.intensity_scale = config.intensity_scale;
  s.provenance.train_split = config.train_split;
  s.provenance.validation_split = config.validation_split;
  s.provenance.seed = config.seed;
  s.provenance.generation = run.chosen_generation;
  s.provenance.generations_run = run.generations_run;
  s.provenance.train_fitness = run.chosen.fitness;
  s.provenance.validation_fitness = run.validation;
  s.provenance.anomalous_removed =
      config.remove_anomalous ? static_cast<int>(result.anomalous.images.size()) : 0;
  if (!IsDetector(config.kind)) {
    const int r = Resolution(dataset, config);
    std::vector<double> raw;
    for (int i : train.indices) raw.push_back(s.Raw(dataset.Image(r, i)));
    CalibratePosition(raw, train.targets, config.position_bins, &s.position_edges,
                      &s.position_values);
  } else {
    const SplitScore v = ScoreSensorOnSplit(s, dataset, config, config.validation_split);
    result.validation_by_category = v.by_category;
    result.validation_count = v.count;
  }
  for (const std::string& split : config.report_splits)
    result.report_scores.push_back(ScoreSensorOnSplit(s, dataset, config, split));
  if (config.baselines)
    result.baselines =
        RunBaselines(MakeBaselineData(dataset, config, train_data, validation_data, report_data),
                     IsDetector(config.kind), config.seed);
  return result;
}

}  // namespace evoball::vision
