// The registry entry "mjcf": a serial arm from an MJCF (MuJoCo) file, read
// by MuJoCo (model/mjcf_chain.hpp) and simulated on the own kernel as a
// ChainPlant (model/chain_plant.hpp), the file's armature, damping and
// friction loss included.
#pragma once

#include "elbench/model/plant.hpp"

namespace elbench::model {

PlantType mjcf_plant_type();

}  // namespace elbench::model
