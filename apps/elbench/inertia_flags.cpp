#include "inertia_flags.hpp"

#include <cmath>
#include <sstream>

namespace elbench::cli {
namespace {

/// NAME=a,b,c,d,e,f: six finite numbers.
std::pair<std::string, model::InertiaEntries> link_inertia_entry(const std::string& entry) {
  const auto bad = [&] {
    return UsageError("--link-inertia: '" + entry + "' is not LINK=ixx,iyy,izz,ixy,ixz,iyz (kg·m², six numbers)");
  };
  const auto eq = entry.find('=');
  if (eq == std::string::npos || eq == 0) throw bad();
  model::InertiaEntries e{};
  std::istringstream in(entry.substr(eq + 1));
  for (std::size_t i = 0; i < e.size(); ++i) {
    char comma = ',';
    if ((i > 0 && !(in >> comma)) || comma != ',' || !(in >> e[i]) || !std::isfinite(e[i])) throw bad();
  }
  if (in >> std::ws; !in.eof()) throw bad();
  return {entry.substr(0, eq), e};
}

double nonnegative(const po::variables_map& vm, const char* flag) {
  if (!vm.count(flag)) return 0.0;
  const double v = vm[flag].as<double>();
  if (!(v >= 0.0 && std::isfinite(v))) throw UsageError(std::string("--") + flag + " must be a number >= 0");
  return v;
}

}  // namespace

po::options_description inertia_options() {
  po::options_description o("URDF inertia remedies (plant keys of the same names; an MJCF file's are its <compiler>'s)");
  o.add_options()("allow-inconsistent-inertia",
                  "accept a link whose inertia no rigid body has, with a warning (plant.allow_inconsistent_inertia)")(
      "balance-inertia",
      "set the principal moments of a link that breaks the triangle inequality to their mean, with a warning "
      "(plant.balance_inertia, MuJoCo's balanceinertia)")(
      "bound-mass", po::value<double>(), "raise a link's mass below KG to KG (plant.bound_mass, MuJoCo's boundmass)")(
      "bound-inertia", po::value<double>(),
      "raise a link's principal moments below X to X kg·m² (plant.bound_inertia, MuJoCo's boundinertia)")(
      "link-inertia", po::value<std::vector<std::string>>()->composing(),
      "use LINK=ixx,iyy,izz,ixy,ixz,iyz (kg·m², about its centre of mass) for the file's inertia "
      "(plant.link_inertia)");
  return o;
}

model::InertiaRemedies inertia_remedies(const po::variables_map& vm) {
  model::InertiaRemedies r;
  r.allow_inconsistent_inertia = vm.count("allow-inconsistent-inertia") > 0;
  r.balance_inertia = vm.count("balance-inertia") > 0;
  r.bound_mass = nonnegative(vm, "bound-mass");
  r.bound_inertia = nonnegative(vm, "bound-inertia");
  if (vm.count("link-inertia")) {
    for (const auto& entry : vm["link-inertia"].as<std::vector<std::string>>()) r.link_inertia.insert(link_inertia_entry(entry));
  }
  return r;
}

}  // namespace elbench::cli
