#include "scenario/symbols.h"

namespace hic::scenario {

std::vector<std::string> measured_symbols(const Scenario& scenario) {
  std::vector<std::string> names;
  for (int i = 1; i <= scenario.axes(); ++i) {
    for (const char* base : {"x", "v", "F", "xm", "vm", "Fm"}) {
      names.push_back(base + std::to_string(i));
    }
  }
  // the plant's joints: q1, q2 for the arm, q1..qn for a serial chain
  struct Joints {
    int operator()(const PortPlant&) const { return 0; }
    int operator()(const ArmPlant&) const { return 2; }
    int operator()(const SerialChainPlant& chain) const { return chain.joints(); }
    int operator()(const ExtensionPlant& plant) const { return plant.joints; }
  };
  const int joints = std::visit(Joints{}, scenario.plant);
  for (int j = 1; j <= joints; ++j) names.push_back("q" + std::to_string(j));
  return names;
}

std::vector<std::string> symbols_for(const Scenario& scenario, const Stage* stage,
                                     ExpressionContext context, std::size_t latch_limit) {
  std::vector<std::string> names{"t", "pi"};
  for (const auto& [name, value] : scenario.parameters) names.push_back(name);
  if (context == ExpressionContext::Source || stage == nullptr) return names;
  names.push_back("ts");
  const std::size_t latches =
      context == ExpressionContext::Command ? stage->latches.size() : latch_limit;
  for (std::size_t k = 0; k < latches && k < stage->latches.size(); ++k) {
    names.push_back(stage->latches[k].name);
  }
  if (context == ExpressionContext::Measure) {
    for (auto& n : measured_symbols(scenario)) names.push_back(std::move(n));
  }
  return names;
}

}  // namespace hic::scenario
