#include "tasks/controller.h"

#include <utility>

#include "gp/languages.h"

namespace evoball::tasks {

world::MotorCommand BitsToCommand(std::uint32_t bits) noexcept {
  auto bit = [bits](int i) { return static_cast<int>((bits >> i) & 1u); };
  world::MotorCommand c;
  c.left = bit(0) * 4 + bit(1) * 2 + bit(2);
  c.right = bit(3) * 4 + bit(4) * 2 + bit(5);
  return c;
}

std::uint32_t CommandToBits(const world::MotorCommand& command) noexcept {
  std::uint32_t bits = 0;
  for (int i = 0; i < 3; ++i) {
    if ((command.left >> (2 - i)) & 1) bits |= 1u << i;
    if ((command.right >> (2 - i)) & 1) bits |= 1u << (3 + i);
  }
  return bits;
}

GpController::GpController(std::shared_ptr<const gp::Individual> individual, Module module)
    : owned_(std::move(individual)),
      individual_(owned_.get()),
      terminals_(&ModuleTerminals(module)) {
  program_.Compile(individual_);
}

GpController::GpController(Module module) : terminals_(&ModuleTerminals(module)) {}

void GpController::SetIndividual(const gp::Individual* individual) {
  individual_ = individual;
  program_.Compile(individual);
}

world::MotorCommand GpController::Act(const world::Observation& observation) noexcept {
  AssembleSensors(*terminals_, observation, &sensors_);
  return BitsToCommand(program_.Evaluate(sensors_.values.data(), sensors_.size));
}

std::shared_ptr<gp::PrimitiveSet> MakeModuleLanguage(Module module, int num_trees) {
  return gp::MakeControllerLanguage(ModuleSensorNames(module), num_trees);
}

}  // namespace evoball::tasks
