// The library's own plants. Adding one: its file in model/, one line here.
#include "elbench/model/mjcf_plant.hpp"
#include "elbench/model/plant.hpp"
#include "elbench/model/three_link_arm.hpp"
#include "elbench/model/two_link_arm.hpp"
#include "elbench/model/urdf_plant.hpp"

namespace elbench::model {

Registry<PlantType>& plant_types() {
  static Registry<PlantType> types = [] {
    Registry<PlantType> r;
    r.add(two_link_arm_type());
    r.add(three_link_arm_type());
    r.add(urdf_plant_type());
    r.add(mjcf_plant_type());
    return r;
  }();
  return types;
}

}  // namespace elbench::model
