#include "elbench/scenario/plant_cache.hpp"

namespace elbench::scenario {

std::shared_ptr<const model::Plant> PlantCache::get(const std::string& key, const Build& build) {
  std::unique_lock<std::mutex> lock(mutex_);
  if (const auto found = plants_.find(key); found != plants_.end()) return found->second;
  if (plants_.size() >= kMaxPlants) {  // plants drawn per unit: built apart, in parallel
    lock.unlock();
    return build();
  }
  // Built under the lock: units that ask for one URDF at once wait for the
  // one reading instead of each reading it (and printing its warnings).
  auto plant = build();
  plants_.emplace(key, plant);
  return plant;
}

}  // namespace elbench::scenario
