#include "plants/plant_registry.h"

#include <map>
#include <mutex>
#include <stdexcept>

#include "common/error.h"

namespace hic::plants {
namespace {

struct Registry {
  std::mutex mutex;
  // Kinds are never removed, so a pointer into the map stays valid.
  std::map<std::string, PlantKind, std::less<>> kinds;
};

Registry& registry() {
  static Registry r;
  return r;
}

}  // namespace

void register_plant_kind(PlantKind kind) {
  if (kind.name.empty()) throw std::invalid_argument("a plant kind needs a name");
  if (!kind.check || !kind.compile || !kind.make) {
    throw std::invalid_argument("plant kind '" + kind.name + "' lacks check, compile or make");
  }
  Registry& r = registry();
  const std::lock_guard<std::mutex> lock(r.mutex);
  if (r.kinds.count(kind.name)) {
    throw std::invalid_argument("plant kind '" + kind.name + "' is registered already");
  }
  std::string name = kind.name;
  r.kinds.emplace(std::move(name), std::move(kind));
}

const PlantKind* find_plant_kind(std::string_view name) {
  Registry& r = registry();
  const std::lock_guard<std::mutex> lock(r.mutex);
  const auto it = r.kinds.find(name);
  return it == r.kinds.end() ? nullptr : &it->second;
}

std::vector<std::string> plant_kind_names() {
  Registry& r = registry();
  const std::lock_guard<std::mutex> lock(r.mutex);
  std::vector<std::string> out;
  for (const auto& [name, kind] : r.kinds) out.push_back(name);
  return out;
}

const PlantKind& plant_kind_of(const scenario::ExtensionPlant& plant) {
  if (const PlantKind* kind = find_plant_kind(plant.kind)) return *kind;
  throw InputError("plant kind '" + plant.kind +
                       "' is not registered in this program (an extension plant: docs/engine.md)",
                   {"", plant.pointer + "/kind", std::nullopt});
}

}  // namespace hic::plants
