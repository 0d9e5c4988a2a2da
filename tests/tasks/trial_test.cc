#include "tasks/trial.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "core/hash.h"
#include "fake_backend.h"

namespace evoball::tasks {
namespace {

using testing::FakeBackend;

// Forward at full speed when the ball detector fires, else turn on the spot to the left.
class SeekController final : public Controller {
 public:
  world::MotorCommand Act(const world::Observation& o) noexcept override {
    ++calls;
    return o.sensors.ball_detector > 0.5 ? world::MotorCommand{7, 7} : world::MotorCommand{2, 4};
  }
  int calls = 0;
};

// Always the same command.
class ConstController final : public Controller {
 public:
  explicit ConstController(world::MotorCommand c) : c_(c) {}
  world::MotorCommand Act(const world::Observation&) noexcept override { return c_; }

 private:
  world::MotorCommand c_;
};

TaskSpec HomingTask() {
  TaskSpec t;
  t.fitness.task = Task::kHoming;
  t.fitness.steps = 200;
  t.trials.repeats = 2;
  for (double th : {0.0, 1.5, 3.0}) {
    world::TrialStart s;
    s.robot = {0.15, 0.15, th};
    s.ball = {0.4, 0.35};
    t.trials.starts.push_back(s);
  }
  return t;
}

TEST(TrialTest, CombinationNamesRoundTrip) {
  for (Combination c :
       {Combination::kMean, Combination::kMin, Combination::kMedian, Combination::kMeanOfMin})
    EXPECT_EQ(ParseCombination(CombinationName(c)), c);
  EXPECT_FALSE(ParseCombination("max").has_value());
}

TEST(TrialTest, CombineFitness) {
  std::vector<double> f{4, 1, 3, 10}, scratch;
  EXPECT_DOUBLE_EQ(CombineFitness(Combination::kMean, f, &scratch), 4.5);
  EXPECT_DOUBLE_EQ(CombineFitness(Combination::kMin, f, &scratch), 1.0);
  EXPECT_DOUBLE_EQ(CombineFitness(Combination::kMedian, f, &scratch), 3.5);
  f.push_back(2);
  EXPECT_DOUBLE_EQ(CombineFitness(Combination::kMedian, f, &scratch), 3.0);
}

TEST(TrialTest, MeanOfMinTakesEachStartsWorstRepeat) {
  // 3 starts x 2 repeats: worst repeats 1, 3, 2 -> mean 2
  const std::vector<double> f{4, 1, 3, 10, 2, 6};
  std::vector<double> scratch;
  EXPECT_DOUBLE_EQ(CombineFitness(Combination::kMeanOfMin, f, &scratch, 2), 2.0);
  // one repeat per start: the plain mean; all trials one start: the min
  EXPECT_DOUBLE_EQ(CombineFitness(Combination::kMeanOfMin, f, &scratch, 1), 26.0 / 6.0);
  EXPECT_DOUBLE_EQ(CombineFitness(Combination::kMeanOfMin, f, &scratch, 6), 1.0);
  // a trailing partial group counts as one start: min(4, 1, 3, 10) = 1, min(2, 6) = 2
  EXPECT_DOUBLE_EQ(CombineFitness(Combination::kMeanOfMin, f, &scratch, 4), 1.5);
}

TEST(TrialTest, TrialSeedsAreDistinctPerCoordinate) {
  const auto a = TrialSeed(1, 0, 0, 0);
  EXPECT_NE(a, TrialSeed(2, 0, 0, 0));
  EXPECT_NE(a, TrialSeed(1, 1, 0, 0));
  EXPECT_NE(a, TrialSeed(1, 0, 1, 0));
  EXPECT_NE(a, TrialSeed(1, 0, 0, 1));
  EXPECT_EQ(a, DeriveSeed(1, {0, 0, 0}));
}

TEST(TrialTest, SeekerReachesBallFromEveryStart) {
  world::WorldParams w;
  FakeBackend backend(w);
  const TaskSpec task = HomingTask();
  Evaluator eval(backend, w, task);
  SeekController c;
  const double f = eval.Evaluate(c, 1, 0, 0);
  ASSERT_EQ(eval.outcomes().size(), 6u);
  const Verdicts v = Judge(Task::kHoming, eval.outcomes());
  EXPECT_TRUE(v.all_succeeded);
  EXPECT_EQ(v.reached_ball, 6);
  EXPECT_GT(f, 100.0);
  EXPECT_LT(f, 200.0);
  EXPECT_EQ(backend.resets(), 6);
}

TEST(TrialTest, SpinnerNeverReachesBall) {
  world::WorldParams w;
  FakeBackend backend(w);
  const TaskSpec task = HomingTask();
  Evaluator eval(backend, w, task);
  ConstController spin({0, 7});
  EXPECT_EQ(eval.Evaluate(spin, 1, 0, 0), 0.0);
  const Verdicts v = Judge(Task::kHoming, eval.outcomes());
  EXPECT_FALSE(v.any_succeeded);
  for (const auto& o : eval.outcomes()) EXPECT_EQ(o.steps_run, 200);
}

TEST(TrialTest, WallCrashEndsTrialEarly) {
  world::WorldParams w;
  FakeBackend backend(w);
  TaskSpec task = HomingTask();
  task.trials.starts.resize(1);
  task.trials.starts[0].robot = {0.1, 0.1, kPi};  // facing the wall x = 0
  task.trials.repeats = 1;
  Evaluator eval(backend, w, task);
  ConstController forward({7, 7});
  EXPECT_EQ(eval.Evaluate(forward, 1, 0, 0), 0.0);
  EXPECT_TRUE(eval.outcomes()[0].robot_hit_wall);
  EXPECT_LT(eval.outcomes()[0].steps_run, 200);
}

TEST(TrialTest, RecordsTrajectoriesOnlyWhenAsked) {
  world::WorldParams w;
  FakeBackend backend(w);
  const TaskSpec task = HomingTask();
  Evaluator eval(backend, w, task);
  SeekController c;
  std::vector<TrialRecord> records;
  const double f = eval.Evaluate(c, 3, 0, 5, &records);
  ASSERT_EQ(records.size(), 6u);
  EXPECT_EQ(records[3].start, 1);
  EXPECT_EQ(records[3].repeat, 1);
  EXPECT_EQ(records[3].seed, TrialSeed(3, 0, 5, 3));
  for (const auto& r : records) {
    ASSERT_EQ(static_cast<int>(r.points.size()), r.outcome.steps_run + 1);
    EXPECT_EQ(r.points.front().step, 0);
    EXPECT_EQ(r.points.back().step, r.outcome.steps_run);
    EXPECT_DOUBLE_EQ(r.points.back().fitness, r.outcome.fitness);
  }
  // recording changes nothing.
  EXPECT_EQ(eval.Evaluate(c, 3, 0, 5), f);
}

TEST(TrialTest, PusherGetsWallBonus) {
  world::WorldParams w;
  FakeBackend backend(w);
  TaskSpec task;
  task.fitness.task = Task::kPushing;
  task.fitness.steps = 200;
  world::TrialStart s;
  s.robot = {0.3, 0.35, 0.0};
  s.ball = {0.36, 0.35};
  task.trials.starts = {s};
  Evaluator eval(backend, w, task);
  ConstController forward({7, 7});
  const double f = eval.Evaluate(forward, 1, 0, 0);
  const auto& o = eval.outcomes()[0];
  EXPECT_TRUE(o.pushed_into_wall);
  EXPECT_TRUE(o.scored);  // straight along the centre line into the goal
  EXPECT_GT(o.wall_step, 0);
  EXPECT_GT(f, 150.0);
  EXPECT_LE(f, 200.0);
}

TEST(TrialTest, NoisyRepeatsDifferButAreReproducible) {
  world::WorldParams w;
  FakeBackend a(w, 0.3), b(w, 0.3);
  const TaskSpec task = HomingTask();
  Evaluator ea(a, w, task), eb(b, w, task);
  SeekController c;
  const double fa = ea.Evaluate(c, 7, 2, 3);
  EXPECT_EQ(fa, eb.Evaluate(c, 7, 2, 3));
  // a different individual index gives different trial seeds, hence different noise.
  bool any_diff = false;
  eb.Evaluate(c, 7, 2, 4);
  for (std::size_t i = 0; i < ea.outcomes().size(); ++i)
    any_diff |= ea.outcomes()[i].reach_step != eb.outcomes()[i].reach_step;
  EXPECT_TRUE(any_diff);
}

// Eight starts at different headings and places, so that their fitnesses differ.
TaskSpec EightStartTask(int subset, Combination combination) {
  TaskSpec t;
  t.fitness.task = Task::kHoming;
  t.fitness.steps = 200;
  t.trials.repeats = 2;
  t.trials.combination = combination;
  t.trials.subset_starts = subset;
  for (int i = 0; i < 8; ++i) {
    world::TrialStart s;
    s.robot = {0.12 + 0.06 * i, 0.15, 0.8 * i};
    s.ball = {0.4, 0.45};
    t.trials.starts.push_back(s);
  }
  return t;
}

TEST(TrialTest, SubsetStartsDrawsKDistinctStartsPerGenerationDeterministically) {
  std::vector<int> a, b;
  std::vector<std::vector<int>> seen;
  for (std::uint64_t g = 0; g < 20; ++g) {
    SubsetStarts(7, g, 8, 3, &a);
    ASSERT_EQ(a.size(), 3u);
    EXPECT_TRUE(std::is_sorted(a.begin(), a.end()));
    EXPECT_EQ(std::adjacent_find(a.begin(), a.end()), a.end()) << "a start drawn twice";
    EXPECT_GE(a.front(), 0);
    EXPECT_LT(a.back(), 8);
    SubsetStarts(7, g, 8, 3, &b);
    EXPECT_EQ(a, b) << "not deterministic for a seed";
    if (std::find(seen.begin(), seen.end(), a) == seen.end()) seen.push_back(a);
  }
  EXPECT_GE(seen.size(), 10u) << "the subsets hardly change between generations";
  // every start drawn about equally often: 20 x 3 / 8 = 7.5 each
  std::vector<int> count(8, 0);
  for (std::uint64_t g = 0; g < 800; ++g) {
    SubsetStarts(7, g, 8, 3, &a);
    for (int s : a) ++count[s];
  }
  for (int c : count) EXPECT_NEAR(c, 300, 60);
  // another run seed draws other subsets
  int differ = 0;
  for (std::uint64_t g = 0; g < 10; ++g) {
    SubsetStarts(7, g, 8, 3, &a);
    SubsetStarts(8, g, 8, 3, &b);
    differ += a != b;
  }
  EXPECT_GE(differ, 5);
  // 0 and k = every start give every start
  SubsetStarts(7, 3, 8, 0, &a);
  EXPECT_EQ(a, (std::vector<int>{0, 1, 2, 3, 4, 5, 6, 7}));
  SubsetStarts(7, 3, 8, 8, &a);
  EXPECT_EQ(a, (std::vector<int>{0, 1, 2, 3, 4, 5, 6, 7}));
}

TEST(TrialTest, TrainingSubsetIsTheGenerationsAndKeepsFullSetSeeds) {
  world::WorldParams w;
  FakeBackend backend(w, 0.3);
  const TaskSpec sub = EightStartTask(3, Combination::kMeanOfMin);
  const TaskSpec full = EightStartTask(0, Combination::kMeanOfMin);
  Evaluator es(backend, w, sub), ef(backend, w, full);
  SeekController c;
  std::vector<int> expected, starts_of_first;
  int differ = 0;
  for (std::uint64_t g = 0; g < 6; ++g) {
    SubsetStarts(11, g, 8, 3, &expected);
    for (std::uint64_t ind : {0u, 4u, 9u}) {
      const int resets = backend.resets();
      const double f = es.EvaluateTraining(c, 11, g, ind, 11);
      EXPECT_EQ(backend.resets() - resets, 6) << "3 starts x 2 repeats";
      ASSERT_EQ(es.trial_starts().size(), 6u);
      for (int i = 0; i < 6; ++i) EXPECT_EQ(es.trial_starts()[i], expected[i / 2]);
      // the same trials (full-set index and seed) as in the full evaluation, combined alone
      ef.Evaluate(c, 11, g, ind);
      std::vector<double> picked, scratch;
      for (int s : expected)
        for (int r = 0; r < 2; ++r) picked.push_back(ef.outcomes()[s * 2 + r].fitness);
      EXPECT_EQ(f, CombineFitness(Combination::kMeanOfMin, picked, &scratch, 2));
    }
    if (g == 0) starts_of_first = expected;
    differ += expected != starts_of_first;
  }
  EXPECT_GE(differ, 3) << "the subset should change between generations";
}

TEST(TrialTest, TrainingWithoutSubsetIsExactlyEvaluate) {
  world::WorldParams w;
  FakeBackend backend(w, 0.3);
  for (Combination comb : {Combination::kMean, Combination::kMeanOfMin, Combination::kMedian}) {
    const TaskSpec none = EightStartTask(0, comb);
    const TaskSpec all = EightStartTask(8, comb);
    Evaluator en(backend, w, none), ea(backend, w, all);
    SeekController c;
    const double f = en.Evaluate(c, 5, 2, 3);
    EXPECT_EQ(en.EvaluateTraining(c, 5, 2, 3, 5), f);
    EXPECT_EQ(en.outcomes().size(), 16u);
    EXPECT_EQ(ea.EvaluateTraining(c, 5, 2, 3, 5), f);
    // Evaluate ignores the subset: every start
    EXPECT_EQ(ea.Evaluate(c, 5, 2, 3), f);
    const TaskSpec two = EightStartTask(2, comb);
    Evaluator e2(backend, w, two);
    EXPECT_EQ(e2.Evaluate(c, 5, 2, 3), f);
    EXPECT_EQ(e2.outcomes().size(), 16u);
  }
}

TEST(TrialTest, GoldenHashOfRecordedTrials) {
  world::WorldParams w;
  FakeBackend backend(w, 0.2);
  const TaskSpec task = HomingTask();
  Evaluator eval(backend, w, task);
  SeekController c;
  std::vector<TrialRecord> records;
  eval.Evaluate(c, 11, 1, 2, &records);
  Fnv1a h;
  for (const auto& r : records) {
    h.Add(r.outcome.fitness);
    for (const auto& p : r.points) {
      h.Add(p.robot.x);
      h.Add(p.robot.y);
      h.Add(p.robot.theta);
      h.Add(static_cast<std::uint64_t>(p.command.left * 8 + p.command.right));
    }
  }
  EXPECT_EQ(h.value(), 8287403440523632069u) << "golden hash changed";
}

}  // namespace
}  // namespace evoball::tasks
