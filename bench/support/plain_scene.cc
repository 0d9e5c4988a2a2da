// The plain benchmark scene: see plain_scene.h.

#include "bench/support/plain_scene.h"

namespace evoball::bench {

double RunScene(world::Backend& backend, std::int64_t steps, std::uint64_t seed) {
  static constexpr double kStarts[4][3] = {
      {0.2, 0.35, 0.0}, {0.6, 0.2, 2.0}, {0.4, 0.55, -1.5}, {0.3, 0.15, 0.8}};
  double checksum = 0.0;
  int trial = 0;
  int in_trial = 200;
  for (std::int64_t i = 0; i < steps; ++i) {
    if (in_trial >= 200 || backend.observation().termination != world::Termination::kNone) {
      const auto& s = kStarts[trial % 4];
      world::TrialStart start;
      start.robot = {s[0], s[1], s[2]};
      start.ball = {0.45, 0.4};
      backend.Reset(start, seed + static_cast<std::uint64_t>(trial));
      ++trial;
      in_trial = 0;
    }
    backend.Step(ReactiveCommand(backend.observation()));
    ++in_trial;
  }
  checksum += backend.observation().robot.x + backend.observation().ball.y();
  return checksum;
}

}  // namespace evoball::bench
