// The replay viewer's camera frames: rendered in vision from the recorded poses and handed to the
// report layer's tracks as data.

#include "cli/replay_frames.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "render/factory.h"

namespace evoball::cli {
namespace {

// Two trials: the robot drives along x towards the ball at the centre spot.
std::vector<report::ReplayTrack> Tracks() {
  std::vector<report::ReplayTrack> tracks(2);
  for (report::ReplayTrack& tk : tracks) {
    tk.trajectory.name = "t.csv";
    for (int t = 0; t < 2; ++t) {
      tasks::TrialRecord r;
      r.trial = t;
      for (int s = 0; s <= 10; ++s) {
        tasks::TrajectoryPoint p;
        p.step = s;
        p.robot = {0.1 + 0.02 * s, 0.35 + 0.05 * t, 0.0};
        p.ball = {0.4, 0.35};
        r.points.push_back(p);
      }
      tk.trajectory.trials.push_back(r);
    }
  }
  return tracks;
}

TEST(ReplayFramesTest, RendersEveryStepFromThePoses) {
  std::string why;
  if (!render::RenderAvailable(&why)) GTEST_SKIP() << "no off-screen rendering here: " << why;
  config::SceneConfig scene;
  scene.camera.output_pixels = 32;
  std::vector<report::ReplayTrack> a = Tracks(), b = Tracks();
  vision::ReplayRenderOptions options;
  ASSERT_TRUE(AddReplayFrames(scene, options, &a, &why)) << why;
  ASSERT_TRUE(AddReplayFrames(scene, options, &b, &why)) << why;
  ASSERT_EQ(a[0].frame_pixels, 32);
  ASSERT_EQ(a[0].frames.size(), 2u);
  EXPECT_EQ(a[0].frames[0].size(), 11u * 32u);
  EXPECT_EQ(a[0].frames, b[0].frames);        // deterministic
  EXPECT_NE(a[0].frames[0], a[0].frames[1]);  // another trial: another path and noise
  // Step 0 of trial 0 faces the ball 0.3 m ahead: the bright ball fills the middle of the image
  // (between the dark goal stripes behind it), and the view changes as the robot drives on.
  const auto mean = [](const std::vector<std::uint8_t>& f, int step, int from, int to) {
    double s = 0.0;
    for (int i = from; i < to; ++i) s += f[step * 32 + i];
    return s / (to - from);
  };
  EXPECT_GT(mean(a[0].frames[0], 0, 13, 19), mean(a[0].frames[0], 0, 0, 4) + 30.0);
  EXPECT_GT(mean(a[0].frames[0], 0, 13, 19), mean(a[0].frames[0], 0, 28, 32) + 30.0);
  EXPECT_NE(std::vector<std::uint8_t>(a[0].frames[0].begin(), a[0].frames[0].begin() + 32),
            std::vector<std::uint8_t>(a[0].frames[0].end() - 32, a[0].frames[0].end()));
  // A still frame differs from the motion-blurred one of a moving step, not of step 0.
  options.motion = false;
  std::vector<report::ReplayTrack> still = Tracks();
  ASSERT_TRUE(AddReplayFrames(scene, options, &still, &why)) << why;
  EXPECT_EQ(std::vector<std::uint8_t>(still[0].frames[0].begin(), still[0].frames[0].begin() + 32),
            std::vector<std::uint8_t>(a[0].frames[0].begin(), a[0].frames[0].begin() + 32));
  EXPECT_NE(still[0].frames[0], a[0].frames[0]);
  const std::string html = report::FormatReplayPage(a, scene.world, report::ReplayOptions{});
  EXPECT_NE(html.find("\"pixels\":32"), std::string::npos);
}

}  // namespace
}  // namespace evoball::cli
