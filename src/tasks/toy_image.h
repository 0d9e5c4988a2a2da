#pragma once
/// @file A toy image task in the classifier language (a benchmark of the GP engine): generated
/// 32-pixel line images with 1-3 bright Gaussian blobs on a noisy background; the class is
/// "the brightest blob is in the left half". A tree's output > 0 means "left"; fitness is the
/// proportion of the training images classified correctly (thesis section 6.3).

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "gp/languages.h"
#include "tasks/experiment.h"

namespace evoball::tasks {

/// Parameters of the generated data and of the language.
struct ToyImageParams {
  int images = 1000;               ///< training images
  int validation_images = 1000;    ///< held-out images for Summary()
  std::uint64_t data_seed = 1;     ///< seed of the generated images (independent of the run)
  double noise_sd = 0.03;          ///< pixel noise standard deviation, intensity units
  gp::ClassifierOptions language;  ///< pixels, function set options
};

/// Generated images and labels: labels[i] is true when image i's brightest blob is left.
struct ToyImageSet {
  gp::ImageBatch batch;      ///< the images (struct of arrays)
  std::vector<char> labels;  ///< 1 = brightest blob in the left half
};

/// Makes `count` images of `pixels` pixels from stream (seed, set); deterministic.
ToyImageSet MakeToyImages(int count, int pixels, double noise_sd, std::uint64_t seed,
                          std::uint64_t set);

/// The toy image experiment (config `task: toy_image`).
class ToyImageExperiment : public Experiment {
 public:
  /// Generates the training and validation sets; validates params (InputError naming keys).
  ToyImageExperiment(const ToyImageParams& task, const gp::GpParams& params);

  std::string name() const override { return "toy_image"; }  ///< "toy_image"
  /// The classifier language of task.language.
  std::shared_ptr<const gp::PrimitiveSet> primitives() const override { return primitives_; }
  /// The GP parameters.
  const gp::GpParams& gp_params() const override { return params_; }
  /// Proportion correct on the training set; one workspace per worker.
  gp::FitnessFn MakeFitness(int num_workers) override;
  /// 1.
  double MaxFitness() const override { return 1.0; }
  /// "train 0.97, validation 0.95, N nodes".
  std::string Summary(const gp::Individual& individual, std::uint64_t trial_seed) override;

  /// Proportion of the set classified correctly.
  static double Accuracy(const gp::Tree& tree, const ToyImageSet& set,
                         gp::ClassifierWorkspace& workspace, std::vector<float>& out);
  /// The training set.
  const ToyImageSet& training() const { return *train_; }

 private:
  ToyImageParams task_;
  gp::GpParams params_;
  std::shared_ptr<const gp::PrimitiveSet> primitives_;
  std::shared_ptr<const ToyImageSet> train_;
  std::shared_ptr<const ToyImageSet> validation_;
};

}  // namespace evoball::tasks
