#include "elbench/study/run_study.hpp"

#include "elbench/experiment/run_cells.hpp"

namespace elbench::study {

std::vector<ControllerRun> run_study(const scenario::Scenario& s, const StudyOptions& options) {
  const std::vector<scenario::ControllerSpec> chosen = select_controllers(s, options.only);
  std::vector<ControllerRun> runs(chosen.size());
  experiment::run_cells(
      chosen.size(),
      [&](std::size_t i) { return std::vector<experiment::Cell>{{experiment::borrowed(s), chosen[i], 0, options.csv_dir}}; },
      [&](std::size_t i, std::size_t, const experiment::Cell&, experiment::CellOutcome&& out) { runs[i] = std::move(out.run); },
      loop_of(options));
  return runs;
}

}  // namespace elbench::study
