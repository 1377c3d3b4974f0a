#pragma once
// The planar surface with a hole that a plant's task meets, for the figures that outline it
// (hic-sim plot, hicsim.plot_*); none for plants without one.
#include <optional>
#include <variant>

#include "scenario/scenario.h"

namespace hic::scenario {

inline std::optional<SurfaceSpec> surface_of(const Plant& plant) {
  struct Surface {
    using Result = std::optional<SurfaceSpec>;
    Result operator()(const PortPlant&) const { return std::nullopt; }
    Result operator()(const ArmPlant& arm) const { return arm.surface; }
    Result operator()(const SerialChainPlant& chain) const { return chain.surface; }
    Result operator()(const ExtensionPlant&) const { return std::nullopt; }
  };
  return std::visit(Surface{}, plant);
}

}  // namespace hic::scenario
