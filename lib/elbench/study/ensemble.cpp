#include "elbench/study/ensemble.hpp"

#include <cstdint>

#include "elbench/base/counter_noise.hpp"

namespace elbench::study {
namespace {
// Salts the sensing seed so the perturbation's numbers are not those of the
// sensor noise at the same address ("REPLICAS" in ASCII).
constexpr std::uint64_t kPerturbationSalt = 0x5245504c49434153ULL;
}  // namespace

scenario::Scenario replica_of(const scenario::Scenario& s, int k, double perturbation) {
  scenario::Scenario r = s;
  if (k == 0) return r;
  const auto replica = static_cast<std::uint64_t>(k);
  auto& sensing = r.problem.sensing;
  Vector& q0 = r.problem.initial.q;
  for (Eigen::Index i = 0; i < q0.size(); ++i) {
    const double u = counter_uniform(sensing.seed ^ kPerturbationSalt, sensing.stream, replica, static_cast<std::uint64_t>(i));
    q0[i] += perturbation * (2.0 * u - 1.0);
  }
  sensing.stream += replica << 32;  // a sweep's runs count below 2^32
  return r;
}

std::vector<std::vector<ControllerRun>> run_replicas(const scenario::Scenario& s, const StudyOptions& options,
                                                     const RepeatOptions& repeat) {
  const std::vector<scenario::ControllerSpec> chosen = select_controllers(s, options.only);
  const auto replicas = static_cast<std::size_t>(repeat.replicas);
  std::vector<scenario::Scenario> scenarios;
  for (std::size_t k = 0; k < replicas; ++k) scenarios.push_back(replica_of(s, static_cast<int>(k), repeat.perturbation));
  std::vector<std::vector<ControllerRun>> runs(replicas, std::vector<ControllerRun>(chosen.size()));
  const std::size_t units = replicas * chosen.size();
  experiment::run_cells(
      units,
      [&](std::size_t u) {
        const std::size_t k = u / chosen.size(), c = u % chosen.size();
        return std::vector<experiment::Cell>{
            {experiment::borrowed(scenarios[k]), chosen[c], static_cast<int>(k), k == 0 ? options.csv_dir : ""}};
      },
      [&](std::size_t u, std::size_t, const experiment::Cell&, experiment::CellOutcome&& out) {
        runs[u / chosen.size()][u % chosen.size()] = std::move(out.run);
      },
      loop_of(options));
  return runs;
}

}  // namespace elbench::study
