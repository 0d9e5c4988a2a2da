#include "tasks/toy_image.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "core/hash.h"
#include "gp/evolution.h"
#include "gp/sexpr.h"

namespace evoball::tasks {
namespace {

TEST(ToyImageTest, ImagesAreDeterministicBalancedAndLabelledByTheBrightestBlob) {
  const ToyImageSet a = MakeToyImages(500, 32, 0.0, 7, 0);
  const ToyImageSet b = MakeToyImages(500, 32, 0.0, 7, 0);
  EXPECT_EQ(a.batch.intensity, b.batch.intensity);
  EXPECT_EQ(a.labels, b.labels);
  const ToyImageSet c = MakeToyImages(500, 32, 0.0, 7, 1);
  EXPECT_NE(a.batch.intensity, c.batch.intensity);
  int left = 0, argmax_agrees = 0;
  for (int i = 0; i < 500; ++i) {
    left += a.labels[i];
    // Without noise the brightest pixel almost always lies in the brightest blob's half.
    argmax_agrees += (a.batch.max_index[i] < 16) == (a.labels[i] != 0);
  }
  EXPECT_GT(left, 200);
  EXPECT_LT(left, 300);
  EXPECT_GT(argmax_agrees, 470);
  Fnv1a h;
  for (float v : a.batch.intensity) h.Add(static_cast<double>(v));
  EXPECT_EQ(h.value(), 4193514627725433438u) << "golden hash of the generated images";
}

TEST(ToyImageTest, IndexTerminalSolutionAndFitness) {
  ToyImageParams t;
  t.language.minmax_index = true;
  t.images = 300;
  t.validation_images = 100;
  ToyImageExperiment exp(t, gp::GpParams{});
  const gp::Individual ind = gp::ParseSexpr("(ROOT (- 15.5 IMAX))", *exp.primitives(), "toy");
  auto fitness = exp.MakeFitness(2);
  gp::EvalContext ctx;
  ctx.worker = 1;
  const double f = fitness(ind, ctx);
  EXPECT_GT(f, 0.9);
  EXPECT_LE(f, 1.0);
  EXPECT_NE(exp.Summary(ind, 0).find("validation"), std::string::npos);
  const gp::Individual flipped = gp::ParseSexpr("(ROOT (- IMAX 15.5))", *exp.primitives(), "toy");
  EXPECT_NEAR(fitness(flipped, ctx), 1.0 - f, 1e-12);
}

TEST(ToyImageTest, EvolutionImprovesOnChance) {
  ToyImageParams t;
  t.images = 300;
  t.validation_images = 0;
  t.language.minmax_index = true;
  gp::GpParams p;
  p.population = 100;
  p.generations = 8;
  ToyImageExperiment exp(t, p);
  gp::Evolution evo(exp.gp_params(), exp.primitives(), exp.MakeFitness(1), nullptr, 3);
  evo.Initialise();
  while (!evo.Done()) evo.RunGeneration();
  EXPECT_GT(evo.Best().fitness, 0.8) << exp.Summary(evo.Best(), 0);
  EXPECT_GT(evo.Best().fitness, evo.Stats()[0].median);
}

TEST(ToyImageTest, BadParametersNameTheKey) {
  ToyImageParams t;
  t.images = 0;
  try {
    ToyImageExperiment exp(t, gp::GpParams{});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "toy_image.images");
  }
}

}  // namespace
}  // namespace evoball::tasks
