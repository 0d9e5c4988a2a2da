#include <memory>

#include "cli/replay_frames.h"
#include "render/factory.h"

namespace evoball::cli {

bool AddReplayFrames(const config::SceneConfig& scene, const vision::ReplayRenderOptions& options,
                     std::vector<report::ReplayTrack>* tracks, std::string* why) {
  std::unique_ptr<render::LineCamera> camera;
  try {
    camera = render::MakeLineCamera(scene.camera, scene.world, scene.appearance);
  } catch (const render::RenderUnavailable& e) {
    if (why) *why = e.what();
    return false;
  }
  std::vector<vision::RecordedPose> poses;
  for (report::ReplayTrack& track : *tracks) {
    track.frame_pixels = camera->params().output_pixels;
    track.frames.clear();
    for (const tasks::TrialRecord& trial : track.trajectory.trials) {
      poses.clear();
      for (const tasks::TrajectoryPoint& p : trial.points)
        poses.push_back({p.step, p.robot, p.ball});
      track.frames.push_back(
          vision::RenderRecordedFrames(*camera, scene.world, options, trial.trial, poses));
    }
  }
  return true;
}

}  // namespace evoball::cli
