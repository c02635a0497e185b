// The same law as a plugin for an installed elbench:
//   elbench run configs/pick_place.yaml --plugin ./libpd_feedforward_plugin.so \
//       --set 'controllers.+={type: pd_feedforward}'
#include <elbench/plugin.hpp>

#include "pd_feedforward.hpp"

ELBENCH_PLUGIN(pd_feedforward::register_law)
