#include "io/builtin_scenarios.h"

#include "io/builtin_scenario_text.h"
#include "io/scenario_loader.h"

namespace hic::io {

scenario::Scenario load_default_scenario(const scenario::ParameterMap& overrides) {
  const auto document = nlohmann::json::parse(generated::kDefaultScenarioText);
  return parse_scenario(document, kDefaultScenarioLabel, overrides);
}

}  // namespace hic::io
