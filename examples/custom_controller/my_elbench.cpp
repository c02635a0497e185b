// A program of your own: elbench's command line with your law registered.
//   my-elbench run configs/pick_place.yaml \
//       --set 'controllers.+={type: pd_feedforward, Kp: [100, 100], Kd: [20, 20]}'
#include <elbench/cli.hpp>

#include "pd_feedforward.hpp"

int main(int argc, char** argv) {
  pd_feedforward::register_law();
  return elbench::cli::main(argc, argv);
}
