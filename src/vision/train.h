#pragma once
/// @file Evolving virtual sensors (thesis sections 6.3, 7.1): steady-state GP over the
/// classifier language on a dataset's training split; fitness is the proportion correct for the
/// detectors (positive output = present) and the rank correlation (ties averaged) of output
/// with ball position for the position sensor. The validation split chooses the final sensor
/// (best validation score of each generation's best) and stops the run on a downturn. The
/// anomalous-image check of section 7.1.1 is reported and, optionally, those images are removed
/// from training and the run repeated. OpenCV ml baselines run on the same splits and pixels.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/thread_pool.h"
#include "gp/languages.h"
#include "gp/params.h"
#include "vision/baselines.h"
#include "vision/dataset.h"
#include "vision/sensor.h"

namespace evoball::vision {

/// A training configuration (configs/sensors/*.yaml).
struct TrainConfig {
  std::string name = "ball_detector";           ///< sensor name (its file name)
  SensorKind kind = SensorKind::kBallDetector;  ///< what to evolve
  gp::ClassifierOptions language;               ///< language (pixels: 32; 16 and 64 possible)
  double intensity_scale = 1.0;                 ///< tree pixel value = grey level * scale
  gp::GpParams gp;                              ///< GP parameters (section 7.1.1)
  std::uint64_t seed = 1;                       ///< GP run seed
  std::string train_split = "train";            ///< split trained on
  std::string validation_split = "validation";  ///< split that chooses the sensor
  /// Position sensor: train on images with only the ball (true, as the thesis) or every image
  /// with the ball visible.
  bool position_ball_only = true;
  int position_bins = 5;          ///< position sensor: output levels of the calibration
  int patience = 15;              ///< stop after this many generations without a better
                                  ///< validation score (0: run all generations)
  double anomalous_share = 0.75;  ///< an image misclassified by at least this share of the
                                  ///< final population is anomalous (section 7.1.1)
  bool remove_anomalous = false;  ///< remove them from training and evolve again
  bool baselines = true;          ///< also train the OpenCV baselines
  /// Further splits the chosen sensor (and the baselines) are scored on after training, e.g.
  /// the mixed `validation` split for a goal detector chosen on `goal_validation`.
  std::vector<std::string> report_splits;
};

/// One generation of a training run.
struct TrainGeneration {
  int generation = 0;       ///< 0 = initial population
  double train_best = 0.0;  ///< best training fitness in the population
  double train_mean = 0.0;  ///< mean training fitness
  double validation = 0.0;  ///< validation score of the generation's best individual
  double mean_size = 0.0;   ///< mean nodes per individual
  double seconds = 0.0;     ///< wall time of the generation, s
};

/// The anomalous-image check (section 7.1.1).
struct AnomalousReport {
  std::vector<int> images;                         ///< dataset indices flagged, ascending
  std::array<int, kNumCategories> per_category{};  ///< flagged per category
  int checked = 0;                                 ///< training images checked
};

/// The chosen sensor's score on one of TrainConfig::report_splits.
struct SplitScore {
  std::string split;   ///< split name
  int images = 0;      ///< images scored
  double score = 0.0;  ///< proportion correct or rank correlation
  /// Accuracy per category (detectors; 0 for categories absent from the split).
  std::array<double, kNumCategories> by_category{};
  std::array<int, kNumCategories> count{};  ///< images per category
};

/// Everything a training run produced.
struct TrainResult {
  Sensor sensor;                         ///< the chosen sensor
  std::vector<TrainGeneration> history;  ///< per generation (of the final run)
  AnomalousReport anomalous;             ///< from the first run's final population
  double first_validation = 0.0;         ///< validation score before removing anomalous images
  /// Validation accuracy per category (detectors; 0 for categories absent from the split).
  std::array<double, kNumCategories> validation_by_category{};
  std::array<int, kNumCategories> validation_count{};  ///< validation images per category
  int train_images = 0;                                ///< images trained on (after any removal)
  int validation_images = 0;                           ///< validation images
  double seconds = 0.0;                                ///< GP time (all runs), s
  std::vector<BaselineResult> baselines;               ///< OpenCV baselines on the same data
  std::vector<SplitScore> report_scores;               ///< one per TrainConfig::report_splits
};

/// The images of a split that a sensor kind trains or validates on, with targets: detectors
/// take every image (target 1 present, 0 absent); the position sensor takes ball images
/// (target: ball position). Throws InputError (key "split") for an unknown or empty split or
/// (key "pixels") a resolution the dataset lacks.
struct SensorData {
  std::vector<int> indices;     ///< dataset indices
  std::vector<double> targets;  ///< per image
};
SensorData SelectSensorData(const Dataset& dataset, const TrainConfig& config,
                            const std::string& split);

/// Validation-style score of a sensor on images: proportion correct (detectors) or rank
/// correlation of raw output with ball position (position sensor).
double ScoreSensor(const Sensor& sensor, const Dataset& dataset, const SensorData& data);

/// Scores a detector or position sensor on a split with the per-category breakdown
/// (detectors). Throws InputError as SelectSensorData.
SplitScore ScoreSensorOnSplit(const Sensor& sensor, const Dataset& dataset,
                              const TrainConfig& config, const std::string& split);

/// Trains a sensor. pool may be null (one thread); results do not depend on its size.
TrainResult TrainSensor(const TrainConfig& config, const Dataset& dataset, ThreadPool* pool);

}  // namespace evoball::vision
