#include "app/experiment_factory.h"

#include <string>

#include "app/backend_setup.h"
#include "config/gp_config.h"
#include "config/task_config.h"
#include "config/toy_image_config.h"
#include "core/error.h"
#include "tasks/multiplexer.h"
#include "tasks/toy_image.h"

namespace evoball::app {

using config::ConfigReader;
namespace {

// Re-throws an InputError raised by a constructor (key only) at the key's line in the config.
template <class F>
auto AtKey(ConfigReader& section, F make) {
  try {
    return make();
  } catch (const InputError& e) {
    if (e.file().empty() && !e.key().empty()) {
      std::string key = e.key();
      const std::string prefix = section.path().empty() ? "" : section.path() + ".";
      if (!prefix.empty() && key.rfind(prefix, 0) == 0) key = key.substr(prefix.size());
      section.Fail(key, e.message());
    }
    throw;
  }
}

std::unique_ptr<tasks::Experiment> MakeMultiplexer6(ConfigReader& root) {
  ConfigReader gp_section = root.Child("gp");
  const gp::GpParams params = ReadGpParams(gp_section);
  return std::make_unique<tasks::MultiplexerExperiment>(params);
}

std::unique_ptr<tasks::Experiment> MakeToyImage(ConfigReader& root) {
  ConfigReader section = root.Child("toy_image");
  const tasks::ToyImageParams task = config::ReadToyImageParams(section);
  ConfigReader gp_section = root.Child("gp");
  const gp::GpParams params = ReadGpParams(gp_section);
  return AtKey(section, [&] {
    return std::unique_ptr<tasks::Experiment>(
        std::make_unique<tasks::ToyImageExperiment>(task, params));
  });
}

}  // namespace

const std::vector<ExperimentEntry>& ExperimentTable() {
  static const std::vector<ExperimentEntry> table = {
      {"multiplexer6", &MakeMultiplexer6,
       "Koza's 6-multiplexer in the controller language (engine benchmark)"},
      {"toy_image", &MakeToyImage,
       "brightest blob left or right in generated 32-pixel strips (classifier benchmark)"},
      {"ball_homing", &MakeRobotExperiment, "ball homing, thesis 8.3 (eq. 8.1)"},
      {"ball_pushing", &MakeRobotExperiment, "ball pushing, thesis 8.4 (eq. 8.2, wall bonus)"},
      {"ball_spiralling", &MakeRobotExperiment, "ball spiralling, thesis 8.5 (eq. 8.3)"},
      {"push_to_goal_hierarchical", &MakeRobotExperiment,
       "push-to-goal arbitrator over pushing and spiralling primitives, thesis 8.6 (eq. 8.4)"},
      {"push_to_goal_monolithic", &MakeRobotExperiment,
       "monolithic push-to-goal primitive, thesis 8.7 (eq. 8.4)"},
  };
  return table;
}

std::unique_ptr<tasks::Experiment> MakeExperiment(ConfigReader& root,
                                                  std::vector<InputFile>* inputs) {
  std::string task;
  root.ReadRequired("task", &task);
  if (inputs) inputs->clear();
  if (inputs && tasks::FindRobotTaskKind(task)) return MakeRobotExperimentWith(root, "", inputs);
  std::string known;
  for (const ExperimentEntry& e : ExperimentTable()) {
    if (task == e.name) return e.make(root);
    known += known.empty() ? "" : ", ";
    known += e.name;
  }
  root.Fail("task", "unknown task '" + task + "' (known: " + known + ")");
}

}  // namespace evoball::app
