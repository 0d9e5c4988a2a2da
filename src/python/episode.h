#pragma once
/// @file One backend running trials of a robot task, step by step, scored by the task's
/// fitness function (tasks::Scorer): the per-step reward is the change of the trial's fitness,
/// so the rewards of a trial sum to the fitness `evoball eval` reports. Used by Backend (one)
/// and VectorBackend (many, stepped together without the GIL).

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "tasks/fitness.h"
#include "tasks/robot_experiment.h"
#include "world/backend.h"
#include "world/params.h"

namespace evoball::python {

/// One backend and the scorer of its current trial.
class Episode {
 public:
  /// Makes the backend; world and fitness must outlive the episode.
  Episode(const tasks::BackendFactory& factory, const world::WorldParams& world,
          const tasks::FitnessParams& fitness);
  /// Starts a trial (Backend::Reset: InputError for a start off the pitch).
  void Reset(const world::TrialStart& start, std::uint64_t seed);
  /// One control step; returns the reward (fitness gained). After the trial ended the backend
  /// still steps (it does nothing after a termination), reward 0, flags unchanged.
  double Step(const world::MotorCommand& command) noexcept;
  /// The observation after the last Reset or Step.
  const world::Observation& observation() const noexcept { return backend_->observation(); }
  /// The trial's fitness so far.
  double fitness() const noexcept { return scorer_.outcome().fitness; }
  /// The outcome so far.
  const tasks::TrialOutcome& outcome() const noexcept { return scorer_.outcome(); }
  /// Control steps since Reset.
  int steps() const noexcept { return t_; }
  /// The trial ended by the task (goal reached, wall hit, backend termination).
  bool terminated() const noexcept { return terminated_; }
  /// The trial ran out of time (T = fitness.steps) without terminating.
  bool truncated() const noexcept { return truncated_; }
  /// terminated() or truncated().
  bool done() const noexcept { return terminated_ || truncated_; }
  /// The backend.
  world::Backend& backend() noexcept { return *backend_; }

 private:
  std::unique_ptr<world::Backend> backend_;
  const world::WorldParams* world_;
  const tasks::FitnessParams* fitness_;
  tasks::Scorer scorer_;
  int t_ = 0;
  bool terminated_ = false;
  bool truncated_ = false;
};

/// The seed of episode k of a slot whose first episode has seed base: base itself for k = 0
/// (so slot seeds match Backend.reset seeds), else Rng::DeriveSeed(base, {k}).
std::uint64_t EpisodeSeed(std::uint64_t base, std::uint64_t episode) noexcept;

/// Output buffers of a VectorBackend, one row per slot (row-major).
struct VectorBuffers {
  std::vector<float> ir;                 ///< n x 8 IR readings, [0, 1]
  std::vector<float> sensors;            ///< n x 3: ball detector, goal detector, ball position
  std::vector<double> robot;             ///< n x 3 robot pose: x m, y m, theta rad
  std::vector<double> ball;              ///< n x 2 ball centre, m
  std::vector<double> reward;            ///< n rewards of the last step (fitness gained)
  std::vector<double> fitness;           ///< n trial fitnesses so far
  std::vector<std::uint8_t> terminated;  ///< n flags: the trial ended in the last step
  std::vector<std::uint8_t> truncated;   ///< n flags: the trial ran out of time in the last step
  std::vector<std::uint8_t> contacts;    ///< n x 4: robot-wall, robot-ball, ball-wall, ball-in-goal
  std::vector<std::int32_t> steps;       ///< n control steps since the slot's reset
  std::vector<std::int64_t> episode;     ///< n episodes started by the slot (0 = the first)
};

/// n episodes stepped together, with per-slot seeds and starts and next-step auto-reset: a slot
/// whose trial ended in one Step is reset at the start of the next (its command ignored, reward
/// 0), to episode k + 1 with EpisodeSeed(seed, k + 1) and the same start.
class VectorEpisodes {
 public:
  /// n >= 1 slots; threads >= 1 workers share the steps (results do not depend on it).
  VectorEpisodes(const tasks::BackendFactory& factory, const world::WorldParams& world,
                 const tasks::FitnessParams& fitness, std::vector<world::TrialStart> starts, int n,
                 int threads);
  ~VectorEpisodes();
  /// Resets every slot: seeds[i] (n values) and start indices (n values into starts()).
  void Reset(std::span<const std::uint64_t> seeds, std::span<const std::int32_t> start_indices);
  /// One step of every slot; commands holds n x 2 level indices, each in 0..7 (checked by the
  /// caller). Allocation-free.
  void Step(std::span<const std::int32_t> commands);
  /// Number of slots.
  int size() const noexcept { return static_cast<int>(slots_.size()); }
  /// The start states slots can use.
  const std::vector<world::TrialStart>& starts() const noexcept { return starts_; }
  /// The output buffers (updated by Reset and Step).
  const VectorBuffers& buffers() const noexcept { return out_; }
  /// Mutable buffers (for exposing them as arrays).
  VectorBuffers& mutable_buffers() noexcept { return out_; }

 private:
  struct Slot;
  struct Pool;
  void ResetSlot(int i);
  void StepSlot(int i, const world::MotorCommand& command) noexcept;
  void Write(int i, double reward) noexcept;

  const world::WorldParams* world_;
  std::vector<world::TrialStart> starts_;
  std::vector<std::unique_ptr<Slot>> slots_;
  std::unique_ptr<Pool> pool_;
  VectorBuffers out_;
};

}  // namespace evoball::python
