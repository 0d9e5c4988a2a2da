// libFuzzer target: the strict YAML config reader over every section of an experiment config
// (the reading of app::ReadBackendSetup and ReadRobotTaskConfig without loading the files the
// config names), a `--set` override taken from the first line, the dump round trip, and the
// other YAML documents read with the same reader (dataset, sensor training and reference-model
// configs, appearance files).

#include <cstddef>
#include <cstdint>
#include <string>

#include "config/bullet_config.h"
#include "config/config_reader.h"
#include "config/dataset_config.h"
#include "config/gp_config.h"
#include "config/lut_config.h"
#include "config/render_config.h"
#include "config/run_config.h"
#include "config/sensor_source_config.h"
#include "config/task_config.h"
#include "config/world_config.h"
#include "fuzz/fuzz_support.h"
#include "io/dataset_io.h"
#include "io/sensor_file.h"
#include "io/sensor_tables.h"
#include "render/line_camera.h"
#include "tasks/fitness.h"

namespace {

using evoball::config::ConfigReader;
namespace config = evoball::config;
namespace fuzz = evoball::fuzz;

// Every section an experiment config can have, read as the experiment factory reads them.
void ReadExperiment(ConfigReader& root) {
  std::string task;
  std::string backend;
  root.Read("task", &task);
  root.Read("backend", &backend);
  (void)config::ReadRunConfig(root);
  ConfigReader w = root.Child("world");
  evoball::world::WorldParams world = config::ReadWorldParams(w);
  evoball::render::CameraParams camera;
  ConfigReader c = root.Child("camera");
  config::ReadCameraConfig(c, &camera, &world.robot);
  ConfigReader s = root.Child("sensors");
  (void)config::ReadSensorSourceConfig(s);
  if (root.Has("tables")) {
    ConfigReader t = root.Child("tables");
    (void)config::ReadTablePaths(t);
  }
  if (root.Has("sensor_tables")) {
    ConfigReader t = root.Child("sensor_tables");
    (void)evoball::io::ReadSensorTablePaths(t);
  }
  ConfigReader l = root.Child("lut");
  (void)config::ReadLutParams(l);
  ConfigReader b = root.Child("bullet");
  (void)config::ReadBulletParams(b);
  evoball::tasks::FitnessParams fitness;
  ConfigReader f = root.Child("fitness");
  fitness = config::ReadFitnessParams(f, fitness);
  if (root.Has("trials")) {
    ConfigReader t = root.Child("trials");
    (void)config::ReadTrialSpec(t, world, &fitness.steps);
  }
  std::vector<std::string> children;
  root.Read("children", &children);
  ConfigReader g = root.Child("gp");
  (void)config::ReadGpParams(g);
  root.Finish();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text = fuzz::Text(data, size);
  fuzz::Accepts([&] {
    ConfigReader root = ConfigReader::FromString(text, "fuzz.yaml");
    const std::string dumped = root.Dump();
    ConfigReader again = ConfigReader::FromString(dumped, "dump.yaml");
    fuzz::Expect(again.Dump() == dumped, "Dump() does not read back to itself");
    ReadExperiment(root);
  });
  // the first line as a --set assignment over the rest
  const std::size_t eol = text.find('\n');
  if (eol != std::string::npos) {
    fuzz::Accepts([&] {
      ConfigReader root = ConfigReader::FromString(text.substr(eol + 1), "fuzz.yaml");
      root.ApplyOverride(text.substr(0, eol), "--set");
      ReadExperiment(root);
    });
  }
  fuzz::Accepts([&] {
    ConfigReader root = ConfigReader::FromString(text, "dataset.yaml");
    (void)evoball::config::ReadDatasetConfig(root);
  });
  fuzz::Accepts([&] {
    ConfigReader root = ConfigReader::FromString(text, "train.yaml");
    (void)evoball::io::ReadTrainConfig(root);
  });
  fuzz::Accepts([&] {
    ConfigReader root = ConfigReader::FromString(text, "reference_model.yaml");
    (void)config::ReadReferenceModel(root);
    root.Finish();
  });
  fuzz::Accepts([&] {
    ConfigReader root = ConfigReader::FromString(text, "appearance.yaml");
    (void)config::ReadAppearance(root);
    root.Finish();
  });
  return 0;
}
