#pragma once
/// @file Baseline learners from OpenCV's ml module (decision tree, random forest, multi-layer
/// perceptron, SVM) trained on the same split and pixels as the GP sensors, scored the same way
/// (proportion correct, or rank correlation for the position sensor). OpenCV stays in
/// baselines.cc.

#include <cstdint>
#include <string>
#include <vector>

namespace evoball::vision {

/// One baseline's scores.
struct BaselineResult {
  std::string method;                ///< "decision_tree", "random_forest", "mlp", "svm"
  double train_score = 0.0;          ///< on the training images
  double validation_score = 0.0;     ///< on the validation images
  double seconds = 0.0;              ///< training time, s
  std::vector<double> extra_scores;  ///< on each BaselineData::extra set, in order
};

/// Row-major feature matrices (images x pixels, grey levels / 255) with targets.
struct BaselineData {
  int features = 0;                          ///< pixels per image
  std::vector<float> train;                  ///< train rows
  std::vector<double> train_y;               ///< 0/1 labels or ball positions
  std::vector<float> validation;             ///< validation rows
  std::vector<double> validation_y;          ///< targets
  std::vector<std::vector<float>> extra;     ///< further scored-only sets (rows as above)
  std::vector<std::vector<double>> extra_y;  ///< their targets
};

/// Trains and scores the four baselines; classification when `classify`, else regression scored
/// by rank correlation. Deterministic for a seed (OpenCV's RNG is seeded from it).
std::vector<BaselineResult> RunBaselines(const BaselineData& data, bool classify,
                                         std::uint64_t seed);

}  // namespace evoball::vision
