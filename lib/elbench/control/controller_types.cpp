// The library's own controllers. Adding one: its header in control/, one line here.
#include "elbench/control/controller_types.hpp"

#include <cmath>
#include <stdexcept>

#include "elbench/control/ablf.hpp"
#include "elbench/control/asmc.hpp"
#include "elbench/control/blf_model.hpp"
#include "elbench/control/cbf.hpp"
#include "elbench/control/cbf_qp.hpp"
#include "elbench/control/mpc.hpp"
#include "elbench/control/slotine_li.hpp"
#include "elbench/control/task_cbf.hpp"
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
    r.add(cbf_qp_type());
    r.add(slotine_li_type());
    r.add(mpc_type());
    r.add(task_cbf_type());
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

void check_tunable(const std::string& law, const std::vector<TunableGain>& gains) {
  for (std::size_t i = 0; i < gains.size(); ++i) {
    const TunableGain& g = gains[i];
    const std::string at = "'" + law + "' tunable gain '" + g.key + "': ";
    if (g.key.empty()) throw std::invalid_argument("'" + law + "' tunable gain " + std::to_string(i) + ": no key");
    for (std::size_t k = 0; k < i; ++k) {
      if (gains[k].key == g.key) throw std::invalid_argument(at + "declared twice");
    }
    if (!(std::isfinite(g.low) && std::isfinite(g.high) && g.low < g.high)) {
      throw std::invalid_argument(at + "its range must be finite numbers, low < high");
    }
    if (g.log && g.low <= 0.0) throw std::invalid_argument(at + "a log-scaled range must be above 0");
    if (!(g.low <= g.default_value && g.default_value <= g.high)) {
      throw std::invalid_argument(at + "its default must lie in its range");
    }
  }
}

}  // namespace elbench::control
