// Replicas of a study: the same scenario run R times with its initial pose
// moved far below any sensor's resolution and its noise redrawn, so a
// verdict of a chaotic loop comes with how often it holds. Replica k is the
// same perturbation for every controller: comparisons stay paired.
#pragma once

#include <string>
#include <vector>

#include "elbench/base/units.hpp"
#include "elbench/study/run_study.hpp"

namespace elbench::study {

/// The half-width of the default perturbation of q(0): 1e-6 deg, 1/300 of
/// one count of a 2^20-count encoder (3.4e-4 deg).
inline constexpr double kDefaultPerturbation = 1e-6 / kDegPerRad;

struct RepeatOptions {
  int replicas = 1;                           ///< R ≥ 1; replica 0 is the scenario as written
  double perturbation = kDefaultPerturbation;  ///< rad: q_i(0) moves by a uniform draw on ±this
};

/// Replica k of s: k = 0 is s itself; for k ≥ 1 each q_i(0) moves by
/// perturbation·(2u − 1), u uniform on [0, 1) addressed by (the sensing
/// seed salted, the run's noise stream, k, i), and the sensors' noise stream
/// is advanced by k·2^32, so replica k's noise is its own and the same for
/// every controller.
scenario::Scenario replica_of(const scenario::Scenario& s, int k, double perturbation);

/// Every chosen controller on every replica, [replica][controller] in
/// selection order; replica 0 alone writes `options.csv_dir` traces. In
/// parallel over replicas and controllers; the result does not depend on
/// the thread count.
std::vector<std::vector<ControllerRun>> run_replicas(const scenario::Scenario& s, const StudyOptions& options,
                                                     const RepeatOptions& repeat);

}  // namespace elbench::study
