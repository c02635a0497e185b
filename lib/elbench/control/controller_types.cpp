// The library's own controllers. Adding one: its header in control/, one line here.
#include "elbench/control/controller_types.hpp"

#include "elbench/control/ablf.hpp"
#include "elbench/control/asmc.hpp"
#include "elbench/control/blf_model.hpp"
#include "elbench/control/cbf.hpp"
#include "elbench/control/computed_torque.hpp"
#include "elbench/control/funnel.hpp"
#include "elbench/control/pd_gravity.hpp"
#include "elbench/control/ppc.hpp"
#include "elbench/control/proposed.hpp"

namespace elbench::control {

Registry<ControllerType>& controller_types() {
  static Registry<ControllerType> types = [] {
    Registry<ControllerType> r;
    r.add(proposed_type());
    r.add(ablf_type());
    r.add(asmc_type());
    r.add(pd_gravity_type());
    r.add(computed_torque_type());
    r.add(ppc_type());
    r.add(funnel_type());
    r.add(blf_model_type());
    r.add(cbf_type());
    r.add(cbf_issf_type());
    return r;
  }();
  return types;
}

std::shared_ptr<const Controller> make_controller(const std::string& type, const ParameterValues& gains,
                                                  const ControllerContext& ctx) {
  const ControllerType* t = controller_types().find(type);
  if (!t) throw ParameterError("type", "unknown controller type '" + type + "'; valid types: " + controller_types().names());
  ParameterReader reader(gains);
  std::shared_ptr<const Controller> c = t->make(reader, ctx);
  reader.reject_unused();
  return c;
}

}  // namespace elbench::control
