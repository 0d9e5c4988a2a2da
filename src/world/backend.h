#pragma once
/// @file The interface every simulator implements (lut, bullet), the keys of a trial's random
/// streams, and the virtual-sensor model that backends call each step. The data they exchange
/// is in world/backend_types.h. Backends come from factories (sim/lut/factory.h,
/// sim/bullet/factory.h); one instance per worker thread, never shared.

#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <string_view>

#include "core/rng.h"
#include "world/backend_types.h"

namespace evoball::world {

/// The random streams of a trial: a backend draws stream s from TrialRng(trial_seed, s), so that
/// switching one noise source off leaves the other streams' numbers unchanged, and a stream has
/// the same key in every backend.
enum class TrialStream : std::uint64_t {
  kMotion = 1,  ///< odometry: the sampled wheel movements
  kIr = 2,      ///< IR reading noise
  kBall = 3,    ///< the ball model's noise (lut; bullet's ball has none)
  kSensor = 4,  ///< the virtual-sensor model (VirtualSensorModel::Sense)
};

/// The generator of stream s of the trial seeded trial_seed: Rng::Derive(trial_seed, {s}).
inline Rng TrialRng(std::uint64_t trial_seed, TrialStream s) {
  return Rng::Derive(trial_seed, {static_cast<std::uint64_t>(s)});
}

/// Produces virtual-sensor readings each step: from characterisation tables (lut, and bullet
/// before live sensors) or from rendered frames and evolved sensors (bullet, live).
/// One instance per backend; mutable state (camera buffers) lives inside it.
class VirtualSensorModel {
 public:
  virtual ~VirtualSensorModel() = default;
  /// Readings for this context; rng is the trial's TrialStream::kSensor stream.
  virtual VirtualReadings Sense(const SenseContext& context, Rng& rng) noexcept = 0;
};

/// Creates one VirtualSensorModel per backend instance (so per worker).
using VirtualSensorFactory = std::function<std::unique_ptr<VirtualSensorModel>()>;

/// A simulator of one robot, one ball and the pitch.
class Backend {
 public:
  virtual ~Backend() = default;
  /// Starts a trial; every random number in it comes from trial_seed (one TrialRng stream per
  /// noise source). Throws InputError for a
  /// start outside the pitch or overlapping a wall.
  virtual void Reset(const TrialStart& start, std::uint64_t trial_seed) = 0;
  /// Applies a command for one control step (RobotParams::control_step_s). After termination
  /// it does nothing. No heap allocation after warm-up.
  virtual void Step(const MotorCommand& command) noexcept = 0;
  /// The observation after the last Reset or Step.
  virtual const Observation& observation() const noexcept = 0;
  /// Poses within the last step (at least its end); the camera integrates exposure over them.
  virtual std::span<const Substep> substeps() const noexcept = 0;
  /// The backend's name ("lut", "bullet").
  virtual std::string_view name() const noexcept = 0;
};

}  // namespace evoball::world
