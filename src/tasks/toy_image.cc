#include "tasks/toy_image.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/error.h"
#include "core/rng.h"

namespace evoball::tasks {

ToyImageSet MakeToyImages(int count, int pixels, double noise_sd, std::uint64_t seed,
                          std::uint64_t set) {
  ToyImageSet out;
  out.batch.Resize(pixels, count);
  out.labels.resize(count);
  std::vector<float> img(pixels);
  const double half = pixels / 2.0;
  for (int i = 0; i < count; ++i) {
    Rng rng = Rng::Derive(seed, {set, static_cast<std::uint64_t>(i)});
    const double background = rng.Uniform(0.05, 0.3);
    const int blobs = rng.UniformInt(1, 3);
    double centre[3], amp[3], sigma[3];
    int brightest = 0;
    for (int b = 0; b < blobs; ++b) {
      // Keep amplitudes at least 0.08 apart so that "brightest" is well defined, and the
      // brightest centre a pixel away from the middle.
      bool ok;
      do {
        centre[b] = rng.Uniform(0.5, pixels - 0.5);
        amp[b] = rng.Uniform(0.2, 0.7);
        sigma[b] = rng.Uniform(0.7, 2.5);
        ok = true;
        for (int k = 0; k < b; ++k) ok = ok && std::fabs(amp[k] - amp[b]) >= 0.08;
      } while (!ok);
      if (amp[b] > amp[brightest]) brightest = b;
    }
    if (std::fabs(centre[brightest] - half) < 1.0)
      centre[brightest] += centre[brightest] < half ? -1.0 : 1.0;
    for (int p = 0; p < pixels; ++p) {
      double v = background + noise_sd * rng.Normal();
      for (int b = 0; b < blobs; ++b) {
        const double d = (p + 0.5 - centre[b]) / sigma[b];
        v += amp[b] * std::exp(-0.5 * d * d);
      }
      img[p] = static_cast<float>(std::clamp(v, 0.0, 1.0));
    }
    out.batch.Set(i, img.data());
    out.labels[i] = centre[brightest] < half;
  }
  return out;
}

ToyImageExperiment::ToyImageExperiment(const ToyImageParams& task, const gp::GpParams& params)
    : task_(task), params_(params) {
  if (task_.images < 1) throw InputError("", 0, "toy_image.images", "must be >= 1");
  if (task_.validation_images < 0)
    throw InputError("", 0, "toy_image.validation_images", "must be >= 0");
  if (!(task_.noise_sd >= 0.0)) throw InputError("", 0, "toy_image.noise_sd", "must be >= 0");
  if (task_.language.pixels < 4 || task_.language.pixels > 4096)
    throw InputError("", 0, "toy_image.pixels", "must be in [4, 4096]");
  params_.Validate();
  primitives_ = gp::MakeClassifierLanguage(task_.language);
  train_ = std::make_shared<ToyImageSet>(
      MakeToyImages(task_.images, task_.language.pixels, task_.noise_sd, task_.data_seed, 0));
  validation_ = std::make_shared<ToyImageSet>(MakeToyImages(
      task_.validation_images, task_.language.pixels, task_.noise_sd, task_.data_seed, 1));
}

double ToyImageExperiment::Accuracy(const gp::Tree& tree, const ToyImageSet& set,
                                    gp::ClassifierWorkspace& workspace, std::vector<float>& out) {
  const int n = set.batch.count;
  if (n == 0) return 0.0;
  out.resize(n);
  gp::EvaluateClassifierBatch(tree, set.batch, out.data(), workspace);
  int correct = 0;
  for (int i = 0; i < n; ++i) correct += (out[i] > 0.0f) == (set.labels[i] != 0);
  return static_cast<double>(correct) / n;
}

gp::FitnessFn ToyImageExperiment::MakeFitness(int num_workers) {
  struct Scratch {
    gp::ClassifierWorkspace workspace;
    std::vector<float> out;
  };
  auto scratch = std::make_shared<std::vector<Scratch>>(std::max(1, num_workers));
  auto train = train_;
  return [scratch, train](const gp::Individual& ind, const gp::EvalContext& ctx) {
    Scratch& s = (*scratch)[ctx.worker];
    return Accuracy(ind.trees[0], *train, s.workspace, s.out);
  };
}

std::string ToyImageExperiment::Summary(const gp::Individual& individual, std::uint64_t) {
  gp::ClassifierWorkspace ws;
  std::vector<float> out;
  char buf[160];
  std::snprintf(buf, sizeof buf, "train %.4f, validation %.4f, %d nodes, depth %d",
                Accuracy(individual.trees[0], *train_, ws, out),
                Accuracy(individual.trees[0], *validation_, ws, out), individual.Size(),
                individual.Depth());
  return buf;
}

}  // namespace evoball::tasks
