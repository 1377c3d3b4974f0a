#include "plants/plant_factory.h"

#include "plants/arm_plant.h"
#include "plants/port_plant.h"
#include "plants/serial_chain_plant.h"

namespace hic::sim {

std::unique_ptr<ControlledPlant> make_plant(const scenario::Scenario& scenario,
                                            expr::SymbolTable& symbols) {
  if (scenario.is_port()) return std::make_unique<PortPlant>(scenario, symbols);
  if (std::holds_alternative<scenario::SerialChainPlant>(scenario.plant)) {
    return std::make_unique<SerialChainPlant>(scenario);
  }
  return std::make_unique<ArmPlant>(scenario);
}

}  // namespace hic::sim
