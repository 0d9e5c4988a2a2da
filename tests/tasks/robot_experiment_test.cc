#include "tasks/robot_experiment.h"

#include <gtest/gtest.h>

#include "core/thread_pool.h"
#include "fake_backend.h"
#include "gp/evolution.h"
#include "gp/sexpr.h"

namespace evoball::tasks {
namespace {

RobotTaskConfig HomingConfig() {
  RobotTaskConfig c;
  c.kind = *FindRobotTaskKind("ball_homing");
  c.task.fitness.task = Task::kHoming;
  c.task.fitness.steps = 120;
  c.task.trials.repeats = 2;
  for (double th : {0.0, 2.0, 4.0}) {
    world::TrialStart s;
    s.robot = {0.15, 0.2, th};
    c.task.trials.starts.push_back(s);
  }
  c.gp.population = 16;
  c.gp.generations = 3;
  c.backend = "fake";
  return c;
}

BackendFactory Fakes(double noise) {
  return [noise] { return std::make_unique<testing::FakeBackend>(world::WorldParams{}, noise); };
}

TEST(RobotExperimentTest, KindsCoverChapter8) {
  EXPECT_EQ(RobotTaskKinds().size(), 5u);
  EXPECT_EQ(FindRobotTaskKind("push_to_goal_monolithic")->module, Module::kMonolithic);
  EXPECT_TRUE(FindRobotTaskKind("push_to_goal_hierarchical")->hierarchical);
  EXPECT_EQ(FindRobotTaskKind("nope"), nullptr);
}

TEST(RobotExperimentTest, HandWrittenHomerScoresAndFitnessIsThreadIndependent) {
  RobotExperiment exp(HomingConfig(), Fakes(0.2));
  EXPECT_EQ(exp.primitives()->num_trees(), 6);
  EXPECT_EQ(exp.MaxFitness(), 120.0);
  // forward (7, 7) when the ball is seen, else spin (2, 4)
  const gp::Individual homer = gp::ParseSexpr(
      "(ROOT (GE ball 0.5) (GE ball ball) (GE ball ball) (GE ball ball) "
      "(GE ball 0.5) (GE ball 0.5))",
      *exp.primitives(), "homer");
  auto fit = exp.MakeFitness(3);
  gp::EvalContext ctx{5, 1, 2, 0};
  const double f0 = fit(homer, ctx);
  ctx.worker = 2;
  EXPECT_EQ(fit(homer, ctx), f0);
  EXPECT_GT(f0, 40.0);
  std::vector<TrialRecord> records;
  std::vector<TrialOutcome> outcomes;
  exp.EvaluateRecorded(homer, 5, &records, &outcomes);
  EXPECT_TRUE(Judge(Task::kHoming, outcomes).all_succeeded);
  EXPECT_NE(exp.Summary(homer, 0).find("6/6 trials reached the ball"), std::string::npos);
}

TEST(RobotExperimentTest, SubsetStartsOnlyInTheEvolutionsFitness) {
  RobotTaskConfig config = HomingConfig();
  config.task.trials.subset_starts = 1;
  config.task.trials.select_candidates = 1;
  config.task.trials.select_repeats = 1;
  RobotExperiment exp(config, Fakes(0.2));
  const gp::Individual homer = gp::ParseSexpr(
      "(ROOT (GE ball 0.5) (GE ball ball) (GE ball ball) (GE ball ball) "
      "(GE ball 0.5) (GE ball 0.5))",
      *exp.primitives(), "homer");
  // the re-test path runs every start; generation 0, individual 0 are its trial seeds
  std::vector<TrialOutcome> outcomes;
  exp.EvaluateRecorded(homer, 5, nullptr, &outcomes);
  ASSERT_EQ(outcomes.size(), 6u);
  // the evolution's fitness runs generation 0's one start, with the same trials and seeds
  std::vector<int> subset;
  SubsetStarts(5, 0, 3, 1, &subset);
  ASSERT_EQ(subset.size(), 1u);
  const int s = subset[0];
  auto fit = exp.MakeFitness(1);
  EXPECT_EQ(fit(homer, gp::EvalContext{5, 0, 0, 0}),
            0.5 * (outcomes[s * 2].fitness + outcomes[s * 2 + 1].fitness));
  // best-of-run re-selection evaluates every start: a run evolved on the subset, its best
  // re-scored on all 3 starts x select_repeats with the selection seeds
  gp::Evolution evo(exp.gp_params(), exp.primitives(), fit, nullptr, 5);
  evo.Initialise();
  while (!evo.Done()) evo.RunGeneration();
  const gp::Individual best = exp.SelectBestOfRun(evo, 5);
  EXPECT_TRUE(best.SameTrees(evo.Best()));
  testing::FakeBackend backend(world::WorldParams{}, 0.2);
  RobotTaskConfig every = config;
  every.task.trials.subset_starts = 0;
  every.task.trials.repeats = 1;
  Evaluator evaluator(backend, every.world, every.task);
  auto controller = exp.MakeController(std::make_shared<const gp::Individual>(evo.Best()));
  EXPECT_EQ(best.fitness,
            evaluator.Evaluate(*controller, 5, RobotExperiment::kSelectionGeneration, 0));
  EXPECT_EQ(evaluator.outcomes().size(), 3u);
}

TEST(RobotExperimentTest, SubsetIsDrawnFromTheRunSeedOnEveryIsland) {
  // MPI islands evaluate with their own seeds (EvalContext::seed); SetRunSeed makes their
  // training subsets those of the run seed, with the trial seeds still the island's
  RobotTaskConfig config = HomingConfig();
  config.task.trials.subset_starts = 1;
  RobotExperiment exp(config, Fakes(0.2));
  const gp::Individual homer = gp::ParseSexpr(
      "(ROOT (GE ball 0.5) (GE ball ball) (GE ball ball) (GE ball ball) "
      "(GE ball 0.5) (GE ball 0.5))",
      *exp.primitives(), "homer");
  exp.SetRunSeed(5);
  auto fit = exp.MakeFitness(1);
  testing::FakeBackend backend(world::WorldParams{}, 0.2);
  RobotTaskConfig every = config;
  every.task.trials.subset_starts = 0;
  Evaluator evaluator(backend, every.world, every.task);
  auto controller = exp.MakeController(std::make_shared<const gp::Individual>(homer));
  std::vector<int> subset;
  int differs_from_island_subset = 0;
  for (int g = 0; g < 6; ++g) {
    const auto gen = static_cast<std::uint64_t>(g);
    SubsetStarts(5, gen, 3, 1, &subset);
    const int s = subset[0];
    for (std::uint64_t island_seed : {77u, 78u}) {
      evaluator.Evaluate(*controller, island_seed, gen, 2);
      const auto& o = evaluator.outcomes();
      EXPECT_EQ(fit(homer, gp::EvalContext{island_seed, g, 2, 0}),
                0.5 * (o[s * 2].fitness + o[s * 2 + 1].fitness));
      std::vector<int> island;
      SubsetStarts(island_seed, gen, 3, 1, &island);
      differs_from_island_subset += island != subset;
    }
  }
  EXPECT_GT(differs_from_island_subset, 0) << "the test cannot tell the seeds apart";
}

TEST(RobotExperimentTest, EvolvesOnFakeBackendReproduciblyAcrossThreads) {
  RobotExperiment a(HomingConfig(), Fakes(0.1));
  RobotExperiment b(HomingConfig(), Fakes(0.1));
  ThreadPool pool(2);
  gp::Evolution ea(a.gp_params(), a.primitives(), a.MakeFitness(1), nullptr, 9);
  gp::Evolution eb(b.gp_params(), b.primitives(), b.MakeFitness(pool.size()), &pool, 9);
  ea.Initialise();
  eb.Initialise();
  while (!ea.Done()) ea.RunGeneration();
  while (!eb.Done()) eb.RunGeneration();
  EXPECT_EQ(ea.Best().fitness, eb.Best().fitness);
  EXPECT_TRUE(ea.Best().SameTrees(eb.Best()));
  EXPECT_GE(ea.Stats().back().best, ea.Stats().front().best);
  const auto files = a.BestArtifacts(ea.Best(), 9);
  ASSERT_EQ(files.size(), 1u);  // no formatter: the primitive file only
  EXPECT_EQ(files[0].first, "best_primitive.txt");
  const Primitive p = ParsePrimitive(files[0].second, "best_primitive.txt", Module::kHoming, 6);
  EXPECT_TRUE(p.individual->SameTrees(ea.Best()));
}

TEST(RobotExperimentTest, HierarchicalEvolvesAnArbitrator) {
  RobotTaskConfig c = HomingConfig();
  c.kind = *FindRobotTaskKind("push_to_goal_hierarchical");
  c.task.fitness.task = Task::kPushToGoal;
  c.task.trials.starts.resize(1);
  c.task.trials.starts[0].robot = {0.3, 0.35, 0.0};
  auto lang = MakeModuleLanguage(Module::kPushing, 6);
  const char* fwd =
      "(ROOT (GE ir0 ir0) (GE ir0 ir0) (GE ir0 ir0) (GE ir0 ir0) (GE ir0 ir0) "
      "(GE ir0 ir0))";
  const char* spin =
      "(ROOT (NOT (GE ir0 ir0)) (GE ir0 ir0) (GE ir0 ir0) (GE ir0 ir0) "
      "(GE ir0 ir0) (GE ir0 ir0))";
  for (const char* s : {fwd, spin}) {
    Primitive p;
    p.module = s == fwd ? Module::kPushing : Module::kSpiralling;
    p.language = lang;
    p.individual = std::make_shared<gp::Individual>(gp::ParseSexpr(s, *lang, "child"));
    c.children.push_back(p);
  }
  RobotExperiment exp(c, Fakes(0.0));
  EXPECT_EQ(exp.primitives()->num_trees(), 1);
  const gp::Individual always_push =
      gp::ParseSexpr("(ROOT (NOT (GE goal goal)))", *exp.primitives(), "arb");
  std::vector<TrialRecord> records;
  std::vector<TrialOutcome> outcomes;
  const double f = exp.EvaluateRecorded(always_push, 1, &records, &outcomes);
  EXPECT_TRUE(outcomes[0].scored);  // straight down the centre line into the goal
  EXPECT_GT(f, 90.0);               // T = 120: scored at about step 25
  for (const auto& p : records[0].points) EXPECT_EQ(p.primitive, 1);
}

}  // namespace
}  // namespace evoball::tasks
