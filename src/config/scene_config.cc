#include "config/scene_config.h"

#include "config/config_reader.h"
#include "config/render_config.h"
#include "config/world_config.h"

namespace evoball::config {

SceneConfig LoadSceneConfig(const std::string& config_path, const std::vector<std::string>& sets,
                            const std::string& appearance_path) {
  SceneConfig scene;
  ConfigReader root = config_path.empty() ? ConfigReader::FromString("{}", "--set")
                                          : ConfigReader::FromFile(config_path);
  for (const std::string& s : sets) root.ApplyOverride(s);
  if (root.Has("world")) {
    ConfigReader section = root.Child("world");
    scene.world = ReadWorldParams(section);
  }
  {
    // absent: an empty mapping, so that optics from `world.robot` are checked too
    ConfigReader section = root.Child("camera");
    ReadCameraConfig(section, &scene.camera, &scene.world.robot);
  }
  scene.appearance = LoadAppearance(appearance_path);
  return scene;
}

}  // namespace evoball::config
