#pragma once
/// @file The controller modules of figure 8.1 and their terminal sets, and the assembly of a
/// module's sensor vector from a world::Observation (noexcept, no allocation).

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "world/backend_types.h"

namespace evoball::tasks {

/// The modules of the decomposition of figure 8.1 (section 8.2) plus the monolithic controller
/// of section 8.7.
enum class Module : int {
  kHoming = 0,      ///< ball homing primitive: ball detector and the 8 IRs
  kPushing = 1,     ///< ball pushing primitive: the 8 IRs
  kSpiralling = 2,  ///< ball spiralling primitive: the 8 IRs
  kPushToGoal = 3,  ///< push-to-goal arbitrator (pushing / spiralling): goal detector and IRs
  kMonolithic = 4,  ///< monolithic push-to-goal primitive (section 8.7): IRs and goal detector
  kRoot = 5,        ///< root arbitrator (homing / push-to-goal): ball detector and IRs
};

/// Number of modules.
inline constexpr int kNumModules = 6;
/// The largest terminal set (8 IRs plus two detectors).
inline constexpr int kMaxSensors = 10;

/// Which observation channel feeds a terminal.
enum class Channel : int {
  kIr0 = 0,           ///< IR 0 (left); kIr0 + i is IR i
  kBallDetector = 8,  ///< the ball detector, 0 or 1
  kGoalDetector = 9,  ///< the goal detector, 0 or 1
};

/// The sensor terminals of a module, in the order the controller language numbers them.
struct TerminalSet {
  std::array<Channel, kMaxSensors> channels{};  ///< channel of terminal i
  int size = 0;                                 ///< number of sensor terminals
};

/// A module's sensor values for one step (no allocation).
struct SensorVector {
  std::array<double, kMaxSensors> values{};  ///< value of terminal i, normalised to [0, 1]
  int size = 0;                              ///< number of values used
};

/// The stable name of a module ("homing", "pushing", "spiralling", "push_to_goal",
/// "monolithic", "root").
std::string_view ModuleName(Module module) noexcept;
/// Parses a module name; nullopt when unknown.
std::optional<Module> ParseModule(std::string_view name) noexcept;
/// All module names, for messages.
std::string ModuleNameList();

/// The terminal set of a module (figure 8.1).
const TerminalSet& ModuleTerminals(Module module) noexcept;
/// The terminal names of a module ("ball", "goal", "ir0".."ir7") for the GP language.
std::vector<std::string> ModuleSensorNames(Module module);
/// The name of one channel ("ir0".."ir7", "ball", "goal").
std::string_view ChannelName(Channel channel) noexcept;

/// Fills *out with the module's terminal values from an observation.
void AssembleSensors(const TerminalSet& terminals, const world::Observation& observation,
                     SensorVector* out) noexcept;

}  // namespace evoball::tasks
