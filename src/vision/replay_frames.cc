#include "vision/replay_frames.h"

#include "core/error.h"
#include "core/rng.h"
#include "world/backend.h"

namespace evoball::vision {

std::vector<std::uint8_t> RenderRecordedFrames(render::LineCamera& camera,
                                               const world::WorldParams& world,
                                               const ReplayRenderOptions& options, int trial,
                                               std::span<const RecordedPose> poses) {
  EVOBALL_CHECK(options.substeps >= 2, "need at least two substeps");
  const int pixels = camera.params().output_pixels;
  render::Lighting lighting;
  lighting.level = options.light;
  render::Frame frame;
  std::vector<world::Substep> substeps(options.substeps);
  const double step_s = world.robot.control_step_s;
  std::vector<std::uint8_t> bytes;
  bytes.reserve(poses.size() * pixels);
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const RecordedPose& p = poses[i];
    Rng rng = Rng::Derive(options.seed, {0x5245504cULL, static_cast<std::uint64_t>(trial),
                                         static_cast<std::uint64_t>(p.step)});  // "REPL"
    if (options.motion && i > 0) {
      const RecordedPose& q = poses[i - 1];
      const double turn = WrapAngle(p.robot.theta - q.robot.theta);
      for (int k = 0; k < options.substeps; ++k) {
        const double s = static_cast<double>(k) / (options.substeps - 1);
        world::Substep& sub = substeps[k];
        sub.t_s = s * step_s;
        sub.robot = {q.robot.x + s * (p.robot.x - q.robot.x),
                     q.robot.y + s * (p.robot.y - q.robot.y), q.robot.theta + s * turn};
        sub.ball = q.ball + s * (p.ball - q.ball);
      }
      camera.RenderMotion(substeps, true, lighting, rng, &frame);
    } else {
      camera.Render(p.robot, &p.ball, lighting, rng, &frame);
    }
    EVOBALL_CHECK(static_cast<int>(frame.pixels.size()) == pixels, "frame size");
    bytes.insert(bytes.end(), frame.pixels.begin(), frame.pixels.end());
  }
  return bytes;
}

}  // namespace evoball::vision
