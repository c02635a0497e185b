// What a ScenarioTemplate holds, for code inside scenario/ that reads the
// tree (a sweep's plan). Sees yaml-cpp; not for use outside scenario/.
#pragma once

#include <memory>

#include "elbench/scenario/marked_tree.hpp"
#include "elbench/scenario/plant_cache.hpp"
#include "elbench/scenario/scenario_template.hpp"
#include "elbench/scenario/yaml_node.hpp"

namespace elbench::scenario {

struct ScenarioTemplate::State {
  std::shared_ptr<const MarkedTree> tree;  ///< after the user's --set
  Source source;                           ///< the file and the user's --set
  mutable PlantCache plants;
};

}  // namespace elbench::scenario
