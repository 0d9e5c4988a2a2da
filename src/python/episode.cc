#include "python/episode.h"

#include <algorithm>
#include <utility>

#include "core/error.h"
#include "core/rng.h"
#include "core/thread_pool.h"

namespace evoball::python {
namespace {

// True when the scorer stopped for a reason of the task, not for running out of time.
bool EndedByTask(const tasks::FitnessParams& p, const tasks::TrialOutcome& o, int t) noexcept {
  if (o.robot_hit_wall || o.termination != world::Termination::kNone) return true;
  switch (p.task) {
    case tasks::Task::kHoming:
      return o.reached_ball;
    case tasks::Task::kPushing:
      return p.wall_bonus && o.ball_hit_wall && o.wall_step == t;
    case tasks::Task::kSpiralling:
      return o.all_sectors;
    case tasks::Task::kPushToGoal:
      return o.scored;
  }
  return false;
}

}  // namespace

Episode::Episode(const tasks::BackendFactory& factory, const world::WorldParams& world,
                 const tasks::FitnessParams& fitness)
    : backend_(factory()), world_(&world), fitness_(&fitness) {
  EVOBALL_CHECK(backend_ != nullptr, "the backend factory returned null");
}

void Episode::Reset(const world::TrialStart& start, std::uint64_t seed) {
  backend_->Reset(start, seed);
  scorer_.Begin(*fitness_, *world_, backend_->observation());
  t_ = 0;
  terminated_ = false;
  truncated_ = false;
}

double Episode::Step(const world::MotorCommand& command) noexcept {
  backend_->Step(command);
  if (done()) return 0.0;
  const double before = scorer_.outcome().fitness;
  ++t_;
  if (scorer_.Step(t_, backend_->observation())) {
    terminated_ = EndedByTask(*fitness_, scorer_.outcome(), t_);
    truncated_ = !terminated_;
  }
  return scorer_.outcome().fitness - before;
}

std::uint64_t EpisodeSeed(std::uint64_t base, std::uint64_t episode) noexcept {
  return episode == 0 ? base : DeriveSeed(base, {episode});
}

struct VectorEpisodes::Slot {
  Episode episode;
  std::uint64_t seed = 0;
  int start = 0;
  std::int64_t count = 0;
};

struct VectorEpisodes::Pool {
  explicit Pool(int threads) : pool(threads) {}
  ThreadPool pool;
};

VectorEpisodes::VectorEpisodes(const tasks::BackendFactory& factory,
                               const world::WorldParams& world, const tasks::FitnessParams& fitness,
                               std::vector<world::TrialStart> starts, int n, int threads)
    : world_(&world), starts_(std::move(starts)), pool_(std::make_unique<Pool>(threads)) {
  EVOBALL_CHECK(n >= 1 && threads >= 1 && !starts_.empty(), "bad VectorEpisodes arguments");
  for (int i = 0; i < n; ++i)
    slots_.push_back(std::make_unique<Slot>(Slot{Episode(factory, world, fitness)}));
  const auto size = static_cast<std::size_t>(n);
  out_.ir.assign(size * world::kNumIr, 0.0f);
  out_.sensors.assign(size * 3, 0.0f);
  out_.robot.assign(size * 3, 0.0);
  out_.ball.assign(size * 2, 0.0);
  out_.reward.assign(size, 0.0);
  out_.fitness.assign(size, 0.0);
  out_.terminated.assign(size, 0);
  out_.truncated.assign(size, 0);
  out_.contacts.assign(size * 4, 0);
  out_.steps.assign(size, 0);
  out_.episode.assign(size, 0);
}

VectorEpisodes::~VectorEpisodes() = default;

void VectorEpisodes::Write(int i, double reward) noexcept {
  const Slot& s = *slots_[i];
  const world::Observation& o = s.episode.observation();
  const auto k = static_cast<std::size_t>(i);
  for (int j = 0; j < world::kNumIr; ++j)
    out_.ir[k * world::kNumIr + j] = static_cast<float>(o.ir[j]);
  out_.sensors[k * 3 + 0] = static_cast<float>(o.sensors.ball_detector);
  out_.sensors[k * 3 + 1] = static_cast<float>(o.sensors.goal_detector);
  out_.sensors[k * 3 + 2] = static_cast<float>(o.sensors.ball_position);
  out_.robot[k * 3 + 0] = o.robot.x;
  out_.robot[k * 3 + 1] = o.robot.y;
  out_.robot[k * 3 + 2] = o.robot.theta;
  out_.ball[k * 2 + 0] = o.ball.x();
  out_.ball[k * 2 + 1] = o.ball.y();
  out_.reward[k] = reward;
  out_.fitness[k] = s.episode.fitness();
  out_.terminated[k] = s.episode.terminated() ? 1 : 0;
  out_.truncated[k] = s.episode.truncated() ? 1 : 0;
  out_.contacts[k * 4 + 0] = o.contacts.robot_wall ? 1 : 0;
  out_.contacts[k * 4 + 1] = o.contacts.robot_ball ? 1 : 0;
  out_.contacts[k * 4 + 2] = o.contacts.ball_wall ? 1 : 0;
  out_.contacts[k * 4 + 3] = o.contacts.ball_in_goal ? 1 : 0;
  out_.steps[k] = s.episode.steps();
  out_.episode[k] = s.count;
}

void VectorEpisodes::ResetSlot(int i) {
  Slot& s = *slots_[i];
  s.episode.Reset(starts_[static_cast<std::size_t>(s.start)],
                  EpisodeSeed(s.seed, static_cast<std::uint64_t>(s.count)));
  Write(i, 0.0);
}

void VectorEpisodes::Reset(std::span<const std::uint64_t> seeds,
                           std::span<const std::int32_t> start_indices) {
  EVOBALL_CHECK(seeds.size() == slots_.size() && start_indices.size() == slots_.size(),
                "one seed and one start per slot");
  for (std::size_t i = 0; i < slots_.size(); ++i) {
    if (start_indices[i] < 0 || static_cast<std::size_t>(start_indices[i]) >= starts_.size())
      throw InputError("", 0, "starts",
                       "start index " + std::to_string(start_indices[i]) + " of slot " +
                           std::to_string(i) + " is not in [0, " + std::to_string(starts_.size()) +
                           ")");
    slots_[i]->seed = seeds[i];
    slots_[i]->start = start_indices[i];
    slots_[i]->count = 0;
  }
  for (std::size_t i = 0; i < slots_.size(); ++i) ResetSlot(static_cast<int>(i));
}

void VectorEpisodes::StepSlot(int i, const world::MotorCommand& command) noexcept {
  Slot& s = *slots_[i];
  const double reward = s.episode.Step(command);
  Write(i, reward);
}

void VectorEpisodes::Step(std::span<const std::int32_t> commands) {
  EVOBALL_CHECK(commands.size() == 2 * slots_.size(), "two levels per slot");
  const int n = size();
  ThreadPool& pool = pool_->pool;
  const auto run = [&](int i) {
    Slot& s = *slots_[i];
    if (s.episode.done()) {
      ++s.count;
      ResetSlot(i);
    } else {
      StepSlot(i, {commands[2 * static_cast<std::size_t>(i)],
                   commands[2 * static_cast<std::size_t>(i) + 1]});
    }
  };
  if (pool.size() == 1) {
    for (int i = 0; i < n; ++i) run(i);
    return;
  }
  // a few chunks per worker: the items are microseconds long
  const int chunk = std::max(1, n / (4 * pool.size()));
  const int chunks = (n + chunk - 1) / chunk;
  pool.ParallelFor(static_cast<std::size_t>(chunks), [&](std::size_t c, int) {
    const int begin = static_cast<int>(c) * chunk;
    const int end = std::min(n, begin + chunk);
    for (int i = begin; i < end; ++i) run(i);
  });
}

}  // namespace evoball::python
