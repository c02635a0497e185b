// Plants built once per distinct `plant:` section: a plant is constant (its
// scratch lives on the caller's stack), so the simulated plant, every
// model-based law's model and every unit of a sweep can share one object,
// and a URDF is read and checked once instead of once per use.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>

#include "elbench/model/plant.hpp"

namespace elbench::scenario {

class PlantCache {
 public:
  using Build = std::function<std::shared_ptr<const model::Plant>()>;

  /// The plant built for `key` (the plant's type and every value of its
  /// section), built by `build` the first time; a build that throws is not
  /// kept. Thread-safe: a plant is built once even when units ask at once.
  std::shared_ptr<const model::Plant> get(const std::string& key, const Build& build);

  /// Distinct plants kept at most: a sweep that draws the plant's own values
  /// builds a plant per unit, and keeping them all would hold a million.
  static constexpr std::size_t kMaxPlants = 16;

 private:
  std::mutex mutex_;
  std::map<std::string, std::shared_ptr<const model::Plant>> plants_;
};

}  // namespace elbench::scenario
