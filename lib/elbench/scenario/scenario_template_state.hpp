// What a ScenarioTemplate holds, for code that reads the tree itself:
// scenario/ and a sweep's plan (sweep/sweep_plan.cpp, which expands its
// draws' paths over it). Sees yaml-cpp; not for use outside the library.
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
