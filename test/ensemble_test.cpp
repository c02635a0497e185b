// Replicas of a study: what a replica changes, that replica 0 is the study
// itself, that results do not depend on threads, and what the summary counts.
#include <catch2/catch.hpp>
#include <cmath>
#include <stdexcept>

#include "elbench/base/units.hpp"
#include "elbench/scenario/load_scenario.hpp"
#include "elbench/study/ensemble.hpp"
#include "elbench/study/ensemble_summary.hpp"

using namespace elbench;

namespace {

std::string scenario_path(const std::string& name) { return std::string(ELBENCH_SOURCE_DIR) + "/configs/" + name; }

scenario::Scenario short_study(std::vector<std::string> extra = {}) {
  std::vector<std::string> sets{"simulation.duration=22", "metrics.window=[20,22]"};
  sets.insert(sets.end(), extra.begin(), extra.end());
  return scenario::load_scenario(scenario_path("pick_place.yaml"), sets);
}

}  // namespace

TEST_CASE("a replica moves q(0) within the perturbation and redraws the noise, and replica 0 is the scenario", "[study][ensemble]") {
  const scenario::Scenario s = short_study();
  const double a = study::kDefaultPerturbation;
  const scenario::Scenario zero = study::replica_of(s, 0, a);
  CHECK(zero.problem.initial.q == s.problem.initial.q);
  CHECK(zero.problem.sensing.stream == s.problem.sensing.stream);
  const scenario::Scenario one = study::replica_of(s, 1, a), two = study::replica_of(s, 2, a);
  const Vector d1 = one.problem.initial.q - s.problem.initial.q, d2 = two.problem.initial.q - s.problem.initial.q;
  CHECK(d1.cwiseAbs().maxCoeff() <= a);
  CHECK(d1.cwiseAbs().minCoeff() > 0.0);
  CHECK(d1 != d2);
  CHECK(study::replica_of(s, 1, a).problem.initial.q == one.problem.initial.q);  // addressed, not drawn
  CHECK(one.problem.initial.qd == s.problem.initial.qd);
  CHECK(one.problem.sensing.stream == s.problem.sensing.stream + (std::uint64_t{1} << 32));
  // Over many replicas the moves fill ±a evenly: the mean of a uniform on
  // [−a, a] is 0 with standard error a/√(3·400) ≈ 0.03 a.
  double sum = 0.0;
  for (int k = 1; k <= 200; ++k) sum += (study::replica_of(s, k, a).problem.initial.q - s.problem.initial.q).sum();
  CHECK(std::abs(sum / 400.0) < 0.15 * a);
}

TEST_CASE("one replica is the study itself, and replicas do not depend on threads", "[study][ensemble]") {
  const scenario::Scenario s = short_study();
  study::StudyOptions options;
  options.only = {"ablf", "pd_gravity"};
  const auto study_runs = study::run_study(s, options);
  const auto single = study::run_replicas(s, options, {1, study::kDefaultPerturbation});
  REQUIRE(single.size() == 1);
  for (std::size_t c = 0; c < study_runs.size(); ++c) {
    CHECK(single[0][c].metrics[metrics::rms_e] == study_runs[c].metrics[metrics::rms_e]);  // bit for bit
    CHECK(single[0][c].result.accepted_steps == study_runs[c].result.accepted_steps);
  }
  study::StudyOptions one = options, two = options;
  one.threads = 1;
  two.threads = 2;
  const auto a = study::run_replicas(s, one, {3, study::kDefaultPerturbation});
  const auto b = study::run_replicas(s, two, {3, study::kDefaultPerturbation});
  for (std::size_t k = 0; k < 3; ++k) {
    for (std::size_t c = 0; c < 2; ++c) CHECK(a[k][c].metrics[metrics::rms_e] == b[k][c].metrics[metrics::rms_e]);
  }
  // Replica 0 alone keeps the motion the report draws, as it alone writes traces; the study keeps it
  // at 121 times, t = 0 first, and none without asking.
  study::StudyOptions drawn = options;
  drawn.trace.motion = true;
  const auto c = study::run_replicas(s, drawn, {3, study::kDefaultPerturbation});
  CHECK(c[0][0].motion.t.size() == static_cast<std::size_t>(experiment::kMotionFrames + 1));
  CHECK(c[0][0].motion.t.front() == 0.0);
  CHECK(c[0][0].motion.q.size() == c[0][0].motion.t.size());
  CHECK(c[1][0].motion.t.empty());
  CHECK(c[2][1].motion.t.empty());
  CHECK(a[0][0].motion.t.empty());
  // A perturbation of 1e-6 deg moves the figures, a little.
  CHECK(a[1][0].metrics[metrics::rms_e] != a[0][0].metrics[metrics::rms_e]);
  CHECK(a[1][0].metrics[metrics::rms_e][0] == Approx(a[0][0].metrics[metrics::rms_e][0]).epsilon(1e-4));
}

TEST_CASE("an ensemble summary counts the verdicts and pairs replicas against the reference", "[study][ensemble]") {
  // Constructed runs, two laws over four replicas: "a" keeps its bound in
  // three and completes all; "b" completes two, keeps in both, and its RMS
  // e1 is a's + 1 deg in each.
  const auto run = [](const std::string& name, bool kept, bool completed, double rms_deg) {
    study::ControllerRun r;
    r.name = name;
    r.result.constraint.kept = kept;
    r.result.end.reason = completed ? sim::EndReason::completed : sim::EndReason::law_domain_exit;
    r.metrics.window_samples = 10;
    r.metrics.run_samples = 10;
    for (auto& v : r.metrics.values) v = Vector::Zero(2);
    r.metrics.values[metrics::rms_e][0] = rms_deg / kDegPerRad;
    return r;
  };
  std::vector<std::vector<study::ControllerRun>> runs;
  for (int k = 0; k < 4; ++k) {
    const double base = 1.0 + k;
    runs.push_back({run("a", k != 3, true, base), run("b", true, k < 2, base + 1.0)});
  }
  const study::EnsembleSummary e = study::summarize_ensemble(runs, "");
  CHECK(e.reference == "a");
  CHECK(e.replicas == 4);
  const auto& a = e.controllers[0];
  const auto& b = e.controllers[1];
  CHECK(a.kept.estimate == 0.75);
  CHECK(a.completed.estimate == 1.0);
  CHECK(b.kept.estimate == 1.0);
  CHECK(b.completed.estimate == 0.5);
  CHECK(a.metrics[metrics::rms_e][0].estimate == Approx(2.5));  // median of 1, 2, 3, 4
  CHECK(b.metrics[metrics::rms_e][0].n == 2);                   // the two completed replicas
  CHECK(a.against[metrics::rms_e].empty());
  const stats::PairedComparison& d = b.against[metrics::rms_e][0];
  CHECK(d.pairs == 2);
  CHECK(d.wins == 0);
  CHECK(d.difference.estimate == Approx(1.0));
  CHECK(study::summarize_ensemble(runs, "b").reference == "b");
  CHECK_THROWS_WITH(study::summarize_ensemble(runs, "c"),
                    "unknown controller 'c' to compare against; this run has: a, b");
}

TEST_CASE("replicas that agree to 1e-9 are said identical, and replicas that differ are not", "[study][ensemble]") {
  // Constructed runs: "same" repeats one figure to 1e-12 relative; "moved" differs at 1e-6; "ended" agrees
  // in its figures but one replica stopped early (another end: not the same run).
  const auto run = [](const std::string& name, double rms_deg, bool completed, int replica) {
    study::ControllerRun r;
    r.name = name;
    r.result.constraint.kept = true;
    r.result.end.reason = completed ? sim::EndReason::completed : sim::EndReason::step_floor;
    r.metrics.window_samples = 10;
    r.metrics.run_samples = 10;
    for (auto& v : r.metrics.values) v = Vector::Constant(2, 0.5);
    r.metrics.values[metrics::rms_e][0] = rms_deg / kDegPerRad;
    // A whole-run figure holds the nudge of q(0) itself: it does not count.
    r.metrics.values[metrics::max_bound_ratio_run][0] = 0.75 + 1e-6 * replica;
    return r;
  };
  std::vector<std::vector<study::ControllerRun>> runs;
  for (int k = 0; k < 3; ++k) {
    runs.push_back({run("same", 2.0 * (1.0 + 1e-12 * k), true, k), run("moved", 2.0 * (1.0 + 1e-6 * k), true, k),
                    run("ended", 2.0, k != 2, k)});
  }
  const study::EnsembleSummary e = study::summarize_ensemble(runs, "");
  CHECK(e.controllers[0].identical);
  CHECK_FALSE(e.controllers[1].identical);
  CHECK_FALSE(e.controllers[2].identical);
  // One replica is no ensemble: nothing to call identical.
  CHECK_FALSE(study::summarize_ensemble({runs[0]}, "").controllers[0].identical);
}
