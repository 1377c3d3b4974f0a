#pragma once
#include <memory>

#include "expr/symbol_table.h"
#include "scenario/scenario.h"
#include "plants/controlled_plant.h"

namespace hic::sim {

// The plant the scenario describes (port or revolute-prismatic arm), with its sources
// compiled against `symbols`.
std::unique_ptr<ControlledPlant> make_plant(const scenario::Scenario& scenario,
                                            expr::SymbolTable& symbols);

}  // namespace hic::sim
