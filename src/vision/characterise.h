#pragma once
/// @file Characterisation of a trained virtual sensor (thesis section 7.2): run it on the test
/// set, bucket the images by image class and by each recorded view parameter, test each
/// parameter within each class by one-way ANOVA (p = 0.01), and build per class a look-up table
/// of zero to two dimensions over the most significant parameters: the probability of a correct
/// output (detectors) or the distribution of the discrete output (position sensor), in the
/// world::SensorCharacterisation format the lut backend reads.

#include <string>
#include <vector>

#include "vision/dataset.h"
#include "vision/sensor.h"
#include "world/sensor_characterisation.h"

namespace evoball::vision {

/// How to characterise.
struct CharacteriseOptions {
  std::string split = "test";  ///< images to run the sensor on
  double alpha = 0.01;         ///< significance level of the per-factor ANOVA
  int bins = 5;                ///< equal-count buckets per factor (at most)
  int min_bucket = 10;         ///< fewest images per bucket (fewer buckets when short)
  int max_dims = 2;            ///< table dimensions per class (0..2)
  /// A second axis whose rank correlation with the first exceeds this is skipped (redundant).
  double max_axis_correlation = 0.7;
};

/// The ANOVA of one factor within one class.
struct FactorTest {
  world::SensorFactor factor = world::SensorFactor::kBallWidthDeg;  ///< the parameter
  std::vector<double> edges;                                        ///< bucket edges (buckets + 1)
  std::vector<int> counts;                                          ///< images per bucket
  std::vector<double> means;                                        ///< response mean per bucket
  double f = 0.0;                                                   ///< F statistic
  double p = 1.0;                                                   ///< p-value
  bool significant = false;                                         ///< p < alpha
};

/// One image class's analysis.
struct ClassAnalysis {
  int image_class = 0;            ///< class index (world::ImageClassName)
  int images = 0;                 ///< test images of this class
  double mean = 0.0;              ///< proportion correct (detector) or mean reading (position)
  std::vector<FactorTest> tests;  ///< every factor tested
  std::vector<world::SensorFactor> factors;  ///< the table's axes (0..2), most significant first
  bool observed = false;  ///< false: no images; the table falls back to its category's mean
};

/// A sensor's characterisation.
struct Characterisation {
  SensorKind kind = SensorKind::kBallDetector;  ///< the sensor
  int images = 0;                               ///< images characterised
  double overall = 0.0;                         ///< accuracy (detectors) or rank correlation
  std::vector<ClassAnalysis> classes;           ///< per image class (NumImageClasses())
  world::DetectorCharacterisation detector;     ///< table (detectors)
  world::PositionCharacterisation position;     ///< table (position sensor)
  /// What could not be built because the dataset's labels lack poses or image classes (an
  /// imported dataset); empty when every table could be built.
  std::string limits;
};

/// The factors recorded for a class: ball factors when the class shows the ball, goal factors
/// when it shows the goal.
std::vector<world::SensorFactor> CandidateFactors(int image_class);

/// Equal-count bucket edges of values: at most `bins` buckets of at least min_bucket values,
/// ties kept in one bucket; fewer than 2 edges when the values cannot be split.
std::vector<double> BucketEdges(std::vector<double> values, int bins, int min_bucket);

/// Characterises a sensor on a dataset split. Throws InputError (key "split") when the split is
/// missing or empty or a category (ball, goal, ball and goal, background) never occurs in it.
Characterisation Characterise(const Sensor& sensor, const Dataset& dataset,
                              const CharacteriseOptions& options);

/// One row per (class, factor) test plus one per class: class, name, images, mean, factor, F, p,
/// significant, chosen (CSV text for tools/plot_sensor.py).
std::string AnalysisCsv(const Characterisation& c);

}  // namespace evoball::vision
