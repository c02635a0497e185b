// elbench tune: CVaR against its integral definition, the search on
// functions whose minimum is known, a one-gain law whose best gain is found
// independently by bisection, determinism across threads, and resuming from
// a journal.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <unistd.h>

#include "elbench/base/exact_text.hpp"
#include "elbench/control/pd_gravity.hpp"
#include "elbench/scenario/load_scenario.hpp"
#include "elbench/sim/metrics_window.hpp"
#include "elbench/sim/simulate.hpp"
#include "elbench/stats/cvar.hpp"
#include "elbench/study/run_study.hpp"
#include "elbench/tune/tune_output.hpp"
#include "elbench/tune/tune_study.hpp"
#include "sim_support.hpp"

using namespace elbench;

namespace {

const std::string kSmall = std::string(ELBENCH_SOURCE_DIR) + "/test/data/tune_small.yaml";

/// CVaR_α as (1/(1 − α)) ∫_α^1 F⁻¹(u) du, F⁻¹ the sample's step quantile
/// function, by the midpoint rule on a fine grid: the definition, computed
/// without the estimator's sorting and weighting.
double cvar_by_integral(std::vector<double> x, double alpha) {
  std::sort(x.begin(), x.end());
  const int steps = 200000;
  double sum = 0.0;
  for (int k = 0; k < steps; ++k) {
    const double u = alpha + (1.0 - alpha) * (k + 0.5) / steps;
    const auto i = static_cast<std::size_t>(std::ceil(u * static_cast<double>(x.size()))) - 1;
    sum += x[std::min(i, x.size() - 1)];
  }
  return sum / steps;
}

/// pd_gravity with its proportional gain the only one tuned.
control::ControllerType one_gain_type() {
  control::ControllerType t = control::pd_gravity_type();
  t.name = "one_gain_pd";
  t.tunable = {{"Kp", 100, 10, 1000, true, true}};
  return t;
}

}  // namespace

TEST_CASE("CVaR is the mean of the worst share, fractional weights included", "[tune][stats]") {
  CHECK(stats::cvar({1, 2, 3, 4}, 0.0) == Approx(2.5));         // the mean
  CHECK(stats::cvar({4, 1, 3, 2}, 0.5) == Approx(3.5));         // the worst two
  CHECK(stats::cvar({1, 2, 3, 4}, 0.6) == Approx(5.8 / 1.6));   // 4 whole, 3 at weight 0.6
  CHECK(stats::cvar({1, 2, 3, 4}, 0.99) == Approx(4.0));
  CHECK(std::isinf(stats::cvar({1, std::numeric_limits<double>::infinity()}, 0.9)));
  std::mt19937 rng{42};
  std::lognormal_distribution<double> d(0.0, 1.0);
  for (const int n : {1, 7, 40}) {
    std::vector<double> x(static_cast<std::size_t>(n));
    for (double& v : x) v = d(rng);
    for (const double alpha : {0.0, 0.5, 0.9, 0.95}) {
      // The integral's midpoint rule errs by at most one step's share of the range.
      CHECK(stats::cvar(x, alpha) == Approx(cvar_by_integral(x, alpha)).epsilon(1e-4));
    }
  }
}

TEST_CASE("the search finds a known minimum, the same one for a seed", "[tune]") {
  const auto bowl = [](const std::vector<double>& u, const std::string&, double = 0.0) {
    return tune::Answer{
        (u[0] - 0.3) * (u[0] - 0.3) + 4 * (u[1] - 0.7) * (u[1] - 0.7) + (u[2] - 0.55) * (u[2] - 0.55) + 1.0};
  };
  const auto a = tune::search({0.5, 0.5, 0.5}, 80, 7, tune::GlobalSearch::crs2, bowl);
  CHECK(a.size() <= 80);
  const auto& best = a[tune::best_of(a)];
  CHECK(best.unit[0] == Approx(0.3).margin(1e-3));
  CHECK(best.unit[1] == Approx(0.7).margin(1e-3));
  CHECK(best.unit[2] == Approx(0.55).margin(1e-3));
  CHECK(a.front().stage == "start");
  CHECK(a.back().stage == "local");
  const auto b = tune::search({0.5, 0.5, 0.5}, 80, 7, tune::GlobalSearch::crs2, bowl);
  REQUIRE(b.size() == a.size());
  for (std::size_t i = 0; i < a.size(); ++i) CHECK(b[i].unit == a[i].unit);  // every point, bit for bit
  CHECK(tune::search({0.5, 0.5, 0.5}, 80, 8, tune::GlobalSearch::crs2, bowl)[1].unit != a[1].unit);  // another seed, another search
  // One dimension (COBYLA for the local stage), a minimum at the edge.
  const auto line = tune::search({0.5}, 30, 1, tune::GlobalSearch::crs2,
                                 [](const std::vector<double>& u, const std::string&, double) {
                                   return tune::Answer{2.0 - u[0]};
                                 });
  CHECK(line[tune::best_of(line)].unit[0] == Approx(1.0).margin(1e-3));
  // ESCH as the global stage: other points, the same minimum, and each
  // point's cost told which stage asked (what a journal's rows record).
  std::vector<std::string> asked;
  const auto esch = tune::search({0.5, 0.5, 0.5}, 80, 7, tune::GlobalSearch::esch,
                                 [&](const std::vector<double>& u, const std::string& stage, double) {
                                   asked.push_back(stage);
                                   return bowl(u, stage);
                                 });
  CHECK(esch[1].unit != a[1].unit);
  const auto& e = esch[tune::best_of(esch)];
  CHECK(e.unit[0] == Approx(0.3).margin(1e-3));
  CHECK(e.unit[1] == Approx(0.7).margin(1e-3));
  CHECK(e.unit[2] == Approx(0.55).margin(1e-3));
  REQUIRE(asked.size() == esch.size());
  for (std::size_t i = 0; i < esch.size(); ++i) CHECK(asked[i] == esch[i].stage);
  CHECK(std::count(asked.begin(), asked.end(), "global") > 0);
}

TEST_CASE("the global stage is a population method wherever it runs: a population and as many trials", "[tune]") {
  // Half the stage where it holds less than two populations of 4 (d + 1); never under d + 2.
  CHECK(tune::global_population(3, 11) == 5);   // budget 160 at 8 draws: 20 candidates, a stage of 11
  CHECK(tune::global_population(3, 47) == 16);  // room for two: 4 (d + 1)
  CHECK(tune::global_population(2, 8) == 4);
  CHECK(tune::least_global_stage(3) == 10);
  // kGlobalShare of the candidates after the start, where that reaches the least stage: floor(0.6 * 19) = 11;
  // floor(0.6 * 16) = 9 < 10, so 17 candidates have none and 18 (floor(10.2) = 10) the first.
  CHECK(tune::global_stage(20, 3) == 11);
  CHECK(tune::global_stage(17, 3) == 0);
  CHECK(tune::least_budget_with_global_stage(3) == 18);
  CHECK(tune::least_budget_with_global_stage(2) == 15);  // floor(0.6 * 14) = 8 = 2 (2 + 2)
  const auto bowl = [](const std::vector<double>& u, const std::string&, double) {
    return tune::Answer{(u[0] - 0.3) * (u[0] - 0.3) + (u[1] - 0.7) * (u[1] - 0.7) + (u[2] - 0.55) * (u[2] - 0.55), false};
  };
  const auto stage_count = [](const std::vector<tune::Evaluation>& e, const char* stage) {
    return std::count_if(e.begin(), e.end(), [&](const tune::Evaluation& x) { return x.stage == stage; });
  };
  const auto small = tune::search({0.5, 0.5, 0.5}, 17, 3, tune::GlobalSearch::crs2, bowl);
  CHECK(stage_count(small, "global") == 0);
  CHECK(stage_count(small, "local") > 0);
  const auto enough = tune::search({0.5, 0.5, 0.5}, 18, 3, tune::GlobalSearch::crs2, bowl);
  CHECK(stage_count(enough, "global") == 10);
}

TEST_CASE("a race leaves CRS2's search point for point and prunes what cannot matter", "[tune][race]") {
  // A bumpy bowl, so that many trials are worse than the population's worst.
  const auto value = [](const std::vector<double>& u) {
    double v = 1.0;
    for (std::size_t i = 0; i < u.size(); ++i) v += (u[i] - 0.3) * (u[i] - 0.3) + 0.05 * std::sin(40.0 * u[i]);
    return v;
  };
  const auto exact = [&](const std::vector<double>& u, const std::string&, double) { return tune::Answer{value(u)}; };
  std::vector<double> asked_above;
  const auto racing = [&](const std::vector<double>& u, const std::string& stage, double above) {
    if (stage == "global") asked_above.push_back(above);
    const double v = value(u);
    return v >= above ? tune::Answer{above, true} : tune::Answer{v};
  };
  for (const std::uint64_t seed : {1u, 2u, 3u}) {
    asked_above.clear();
    const auto plain = tune::search({0.5, 0.5, 0.5}, 120, seed, tune::GlobalSearch::crs2, exact);
    const auto raced = tune::search({0.5, 0.5, 0.5}, 120, seed, tune::GlobalSearch::crs2, racing, tune::Prune::race);
    long pruned = 0, global = 0;
    for (std::size_t i = 0; i < plain.size() && plain[i].stage != "local"; ++i) {
      REQUIRE(i < raced.size());
      CHECK(raced[i].unit == plain[i].unit);  // the global stage: the same points, bit for bit
      CHECK(raced[i].stage == plain[i].stage);
      if (raced[i].pruned) {
        ++pruned;
        CHECK(plain[i].cost >= raced[i].cost);  // a pruned cost is a lower bound of the true one
      } else {
        CHECK(raced[i].cost == plain[i].cost);
      }
      global += raced[i].stage == "global";
    }
    // The first population (4 (d + 1) = 16 with the start) is never raced; then every trial is.
    REQUIRE(asked_above.size() >= 16);
    for (std::size_t k = 0; k < 15; ++k) CHECK(std::isinf(asked_above[k]));
    CHECK(std::isfinite(asked_above[15]));
    CHECK(pruned * 5 >= global);  // the race saves work, or it would say nothing
    // The best of the global stage is the unpruned one's, so the local stage starts where it did.
    std::size_t last_global = 0;
    while (plain[last_global + 1].stage == "global") ++last_global;
    const std::vector<tune::Evaluation> a(plain.begin(), plain.begin() + last_global + 1);
    const std::vector<tune::Evaluation> b(raced.begin(), raced.begin() + last_global + 1);
    CHECK(a[tune::best_of(a)].unit == b[tune::best_of(b)].unit);
    // A local-stage candidate is raced against the incumbent, so none it prunes is below the best found.
    const double best = raced[tune::best_of(raced)].cost;
    for (const auto& e : raced) {
      if (e.pruned) CHECK(e.cost >= best);
    }
  }
}

TEST_CASE("an RMS torque budget makes runs over it infeasible, as the p99 budget does", "[tune]") {
  const std::string text = scenario::read_scenario_file(kSmall);
  // Gains stiff enough to keep tune_small's bound on every draw.
  const std::vector<std::string> stiff{"controllers.pd_gravity.Kp=[1000,1000]", "controllers.pd_gravity.Kd=[100,100]"};
  const auto scored = [&](const std::string& budget) {
    const auto plan = tune::TunePlan::parse(text, kSmall, {"tune.torque_p99=none", "tune.torque_rms=" + budget});
    return tune::score(plan, plan.train(), "pd_gravity", stiff, 1);
  };
  const tune::DrawScores free = scored("none");
  REQUIRE(free.infeasible == 0);  // else the budgets below prove nothing
  // The largest RMS |τ| over the draws, from the runs themselves.
  const auto plan = tune::TunePlan::parse(text, kSmall, {});
  double largest = 0.0;
  for (long i = 0; i < plan.train().runs(); ++i) {
    const auto s = plan.train().scenario(i, 0, stiff);
    const auto run = study::run_controller(s, study::select_controllers(s, {"pd_gravity"}).front());
    largest = std::max(largest, run.metrics[metrics::rms_tau].maxCoeff());
  }
  CHECK(scored(exact_text(1.01 * largest)).infeasible == 0);
  const double budget = 0.99 * largest;
  const tune::DrawScores over = scored(exact_text(budget));
  CHECK(over.infeasible >= 1);
  // A run over the budget ends at the first window sample from which its
  // RMS |τ| cannot end within it (the window's energy so far over the whole
  // window's sample count), and costs by the share of the run after it:
  // found here on each draw's whole run, sample by sample.
  double latest_share = 0.0;
  long over_budget = 0;
  for (long i = 0; i < plan.train().runs(); ++i) {
    const auto s = plan.train().scenario(i, 0, stiff);
    const auto spec = study::select_controllers(s, {"pd_gravity"}).front();
    test::Recorder whole;
    sim::SimulationOptions options = s.simulation;
    options.window_start = s.window_start;
    options.window_end = s.window_end;
    sim::simulate(*s.plant, *spec.law, s.problem, options, whole);
    const auto in_window = [&](const sim::Sample& x) { return sim::in_metrics_window(x.t, s.window_start, s.window_end); };
    const auto n = static_cast<double>(std::count_if(whole.samples.begin(), whole.samples.end(), in_window));
    Vector energy = Vector::Zero(s.dofs());
    for (const sim::Sample& x : whole.samples) {
      if (!in_window(x)) continue;
      energy += x.tau.cwiseAbs2();
      if ((energy / n).cwiseSqrt().maxCoeff() > budget) {
        latest_share = std::max(latest_share, 1.0 - x.t / s.simulation.duration);
        // Recorded as it ended: when, and why.
        CHECK(over.ends[static_cast<std::size_t>(i)] == "stopped_over_budget");
        CHECK(over.end_t[static_cast<std::size_t>(i)] == x.t);
        ++over_budget;
        break;
      }
    }
  }
  CHECK(over_budget == over.infeasible);
  REQUIRE(latest_share > 0.0);
  CHECK(*std::max_element(over.objective_terms.begin(), over.objective_terms.end()) ==
        Approx(1e6 * (1 + latest_share)).epsilon(1e-12));
}

TEST_CASE("a one-gain law's best gain, found by bisection, is what tune finds", "[tune]") {
  static const bool registered = [] {
    control::controller_types().add(one_gain_type());
    return true;
  }();
  (void)registered;
  // Every draw alike (a payload of 1 kg): the objective is the one run's
  // worst-joint RMS e, which falls as Kp grows while joint 1's p99 |τ|
  // rises; with a budget of 47 N·m the best Kp is where p99 reaches it.
  const std::vector<std::string> sets{"controllers=[{type: one_gain_pd}]", "sweep.draws={payloads.0.mass: {uniform: [1, 1]}}",
                                      "tune={train: {runs: 2, seed: 1}, test: {runs: 2, seed: 2}, torque_p99: [47, 100]}"};
  const std::string text = scenario::read_scenario_file(kSmall);
  const auto p99_at = [&](double kp) {
    const std::string k = exact_text(kp);
    const auto s = scenario::parse_scenario(text, kSmall,
                                            {"controllers=[{type: one_gain_pd}]", "payloads.0.mass=1",
                                             "controllers.one_gain_pd.Kp=[" + k + "," + k + "]"});
    const auto run = study::run_controller(s, s.controllers.front());
    REQUIRE(run.result.constraint.kept);  // feasible on the whole bracket below
    return run.metrics[metrics::p99_tau][0];
  };
  double lo = 200, hi = 400;  // p99 45.6 and 48.9 N·m
  REQUIRE(p99_at(lo) < 47.0);
  REQUIRE(p99_at(hi) > 47.0);
  for (int i = 0; i < 40; ++i) ((p99_at(0.5 * (lo + hi)) < 47.0) ? lo : hi) = 0.5 * (lo + hi);
  const auto plan = tune::TunePlan::parse(text, kSmall, sets);
  tune::TuneOptions o;
  o.budget = 2 * 40;  // 40 evaluations of 2 draws
  const auto t = tune::tune(plan, o);
  REQUIRE(t.size() == 1);
  // Feasible, and below the boundary by no more than the search resolves
  // against a cliff: 2 % of Kp (0.4 % of the log range).
  CHECK(t[0].tuned_gains[0] <= lo * (1 + 1e-9));
  CHECK(t[0].tuned_gains[0] >= 0.98 * lo);
  CHECK(t[0].test_tuned.infeasible == 0);
}

TEST_CASE("a tune is the same on one thread and two, and resumes from its journal", "[tune]") {
  const std::string text = scenario::read_scenario_file(kSmall);
  const auto plan = tune::TunePlan::parse(text, kSmall, {});
  const auto dir = std::filesystem::temp_directory_path() / ("elbench_tune_test_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  tune::TuneOptions o;
  o.budget = 4 * 18;  // 18 candidates: the least with a global stage for asmc's 3 gains
  o.only = {"asmc"};
  o.fingerprint = "test";
  o.threads = 1;
  const auto one = tune::tune(plan, o);
  o.threads = 2;
  o.journal_dir = dir.string();
  const auto two = tune::tune(plan, o);
  REQUIRE(one[0].evaluations.size() == two[0].evaluations.size());
  for (std::size_t i = 0; i < one[0].evaluations.size(); ++i) {
    CHECK(one[0].evaluations[i].unit == two[0].evaluations[i].unit);
    CHECK(one[0].evaluations[i].cost == two[0].evaluations[i].cost);
  }
  CHECK(one[0].tuned_gains == two[0].tuned_gains);

  // A kill after five evaluations leaves five rows (each write is whole);
  // the rerun replays them and goes on to what the whole tune found.
  const auto journal = dir / "evaluations-asmc.csv";
  std::ifstream in(journal);
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  REQUIRE(lines.size() == 2 + one[0].evaluations.size());
  {
    std::ofstream out(journal);
    for (std::size_t i = 0; i < 2 + 5; ++i) out << lines[i] << "\n";
  }
  for (std::size_t i = 2; i < lines.size(); ++i) {  // each row names its stage as it is written
    CHECK(lines[i].find(i == 2 ? ",start," : ",global,") != std::string::npos);
    if (i == 2 + 5) break;
  }
  const auto resumed = tune::tune(plan, o);
  CHECK(resumed[0].replayed == 5);
  REQUIRE(resumed[0].evaluations.size() == one[0].evaluations.size());
  for (std::size_t i = 0; i < one[0].evaluations.size(); ++i) {
    CHECK(resumed[0].evaluations[i].unit == one[0].evaluations[i].unit);
    CHECK(resumed[0].evaluations[i].cost == one[0].evaluations[i].cost);
  }
  CHECK(resumed[0].tuned_gains == one[0].tuned_gains);
  // A journal of another tune is refused, not replayed.
  o.fingerprint = "another";
  CHECK_THROWS_WITH(tune::tune(plan, o), Catch::Contains("a journal of another tune"));
  std::filesystem::remove_all(dir);
}

TEST_CASE("a tune whose best point is its start reports the default gains exactly", "[tune]") {
  const std::string text = scenario::read_scenario_file(kSmall);
  const auto plan = tune::TunePlan::parse(text, kSmall, {});
  tune::TuneOptions o;
  o.budget = plan.train().runs();  // one evaluation: the start alone
  o.only = {"asmc"};
  const auto t = tune::tune(plan, o);
  REQUIRE(t[0].evaluations.size() == 1);
  CHECK(t[0].tuned_gains == t[0].default_gains);  // not exp(log(x)) of them
}

TEST_CASE("tune.seeds runs independent searches, each the single search of its seed, and keeps the median's gains",
          "[tune]") {
  const std::string text = scenario::read_scenario_file(kSmall);
  // A looser bound: the law keeps it on most draws, so the searches' scores differ.
  const std::vector<std::string> looser{"bounds.rho_ss_deg=[30,40]"};
  std::vector<std::string> seeded = looser;
  seeded.push_back("tune.seeds=3");
  const auto plan = tune::TunePlan::parse(text, kSmall, seeded);
  REQUIRE(plan.seeds() == 3);
  tune::TuneOptions o;
  o.budget = 4 * 12;
  o.only = {"pd_gravity"};
  o.fingerprint = "test";
  o.seed = 7;
  long total = 0, counted = 0;
  o.on_start = [&](long t) { total = t; };
  o.on_done = [&](long simulations, bool) { counted += simulations; };
  const auto three = tune::tune(plan, o);
  REQUIRE(three[0].searches.size() == 3);
  // The progress count covers every search (a search may stop short of its budget).
  long evaluated = 0;
  for (const auto& s : three[0].searches) evaluated += static_cast<long>(s.evaluations.size());
  CHECK(counted == evaluated * plan.train().runs() + 4 * plan.test().runs());
  CHECK(counted <= total);
  CHECK(three[0].simulations == evaluated * plan.train().runs());
  // Each search is the one-seed tune from its seed, bit for bit.
  const auto single = tune::TunePlan::parse(text, kSmall, looser);
  std::vector<double> objectives;
  for (std::size_t k = 0; k < 3; ++k) {
    tune::TuneOptions one = o;
    one.seed = 7 + k;
    one.on_start = nullptr;
    one.on_done = nullptr;
    const auto alone = tune::tune(single, one);
    const tune::SeedSearch& s = three[0].searches[k];
    CHECK(s.seed == 7 + k);
    CHECK(s.tuned_gains == alone[0].tuned_gains);
    CHECK(s.test_tuned.costs == alone[0].test_tuned.costs);
    CHECK(s.test_objective == tune::objective(alone[0].test_tuned, single.cvar_level()));
    objectives.push_back(s.test_objective);
  }
  // The kept search is the median by test objective, the earlier seed on a tie.
  std::vector<std::size_t> order{0, 1, 2};
  std::stable_sort(order.begin(), order.end(), [&](auto a, auto b) { return objectives[a] < objectives[b]; });
  CHECK(three[0].median_search == order[1]);
  CHECK(three[0].tuned_gains == three[0].searches[order[1]].tuned_gains);
  // More than 100, or a fraction, is refused with the key.
  CHECK_THROWS_WITH(tune::TunePlan::parse(text, kSmall, {"tune.seeds=2.5"}), Catch::Contains("tune.seeds"));
}

TEST_CASE("a tune with several searches per law ranks the laws with intervals in its summary and table", "[tune]") {
  const std::string text = scenario::read_scenario_file(kSmall);
  const auto plan = tune::TunePlan::parse(text, kSmall, {"bounds.rho_ss_deg=[30,40]", "tune.seeds=2"});
  tune::TuneOptions o;
  o.budget = 4 * 3;
  o.fingerprint = "test";
  const auto tunings = tune::tune(plan, o);
  REQUIRE(tunings.size() == 2);
  const tune::TuneInfo info = tune::tune_info(plan, "test", o.budget, o.seed);
  const auto j = nlohmann::json::parse(tune::tune_summary_json(info, tunings));
  REQUIRE(j["ranking"].is_object());
  CHECK(j["ranking"]["laws"] == nlohmann::json({"asmc", "pd_gravity"}));
  double ranks = 0.0;
  for (const auto& r : j["ranking"]["rank"]) {
    ranks += r["estimate"].get<double>();
    CHECK(r["interval_95"][0].get<double>() <= r["estimate"].get<double>());
    CHECK(r["interval_95"][1].get<double>() >= r["estimate"].get<double>());
  }
  CHECK(ranks == 3.0);  // 1 + 2, or two shared 1.5s
  const auto& p = j["ranking"]["probability_of_improvement"];
  CHECK(p[0][1]["estimate"].get<double>() + p[1][0]["estimate"].get<double>() == Approx(1.0));
  std::ostringstream table;
  tune::print_tune_table(table, info, tunings);
  CHECK_THAT(table.str(), Catch::Contains("ranking over 2 searches per law"));
}

TEST_CASE("a tuned loop that turns stiff is counted per draw, a default one is not", "[tune]") {
  const std::string text = scenario::read_scenario_file(kSmall);
  const auto plan = tune::TunePlan::parse(text, kSmall, {"tune.integrator=auto"});
  // asmc with the gains a pick_place tune found: its loop holds dopri5 under 0.5 ms steps.
  const std::vector<std::string> tuned{"controllers.asmc.lambda=[125,125]", "controllers.asmc.K=[4.5,4.5]",
                                       "controllers.asmc.gamma=378"};
  const tune::DrawScores stiff = tune::score(plan, plan.train(), "asmc", tuned, 2);
  const tune::DrawScores plain = tune::score(plan, plan.train(), "asmc", {}, 2);
  CHECK(stiff.stiff == plan.train().runs());
  CHECK(plain.stiff == 0);
  // Under dopri5 the same tuned loop is caught by its mean step instead.
  const auto explicit_plan = tune::TunePlan::parse(text, kSmall, {});
  CHECK(tune::score(explicit_plan, explicit_plan.train(), "asmc", tuned, 2).stiff == plan.train().runs());
}

TEST_CASE("tune.conditions: every run under them, and the tuned gains scored as written too", "[tune][conditions]") {
  const std::string text = scenario::read_scenario_file(kSmall);
  const std::vector<std::string> under{
      "tune.conditions={simulation: {control: sampled, control_rate: 500, integrator: rk4, dt: 1.0e-4}, "
      "actuation: {delay: 0.002}}",
      "tune.test.runs=4"};
  const auto plan = tune::TunePlan::parse(text, kSmall, under);
  CHECK(plan.conditions() == std::vector<std::string>{"simulation.control=sampled", "simulation.control_rate=500",
                                                     "simulation.integrator=rk4", "simulation.dt=1.0e-4",
                                                     "actuation.delay=0.002"});
  // Every training and test draw runs under them; the as-written test draws do not.
  for (const auto* draws : {&plan.train(), &plan.test()}) {
    const scenario::Scenario s = draws->scenario(0, 0);
    CHECK(s.simulation.control == sim::ControlMode::sampled);
    CHECK(s.simulation.control_rate == 500.0);
    CHECK(s.problem.actuation.delay_periods == 1);  // 2 ms at 500 Hz
  }
  REQUIRE(plan.test_as_written().has_value());
  const scenario::Scenario written = plan.test_as_written()->scenario(0, 0);
  CHECK(written.simulation.control == sim::ControlMode::continuous);
  CHECK(written.problem.actuation.delay_periods == 0);
  CHECK_FALSE(tune::TunePlan::parse(text, kSmall, {}).test_as_written().has_value());

  // The transfer is the tuned gains scored on the test draws of the plan without conditions, bit for bit.
  tune::TuneOptions o;
  o.budget = plan.train().runs() * 3;
  o.only = {"pd_gravity"};
  o.threads = 1;
  const auto tuned = tune::tune(plan, o);
  REQUIRE(tuned.size() == 1);
  REQUIRE(tuned[0].transfer.has_value());
  const auto plain = tune::TunePlan::parse(text, kSmall, {"tune.test.runs=4"});
  const auto sets = tune::gain_sets("pd_gravity", tuned[0].space, tuned[0].tuned_gains, plain.train().dofs());
  const tune::DrawScores again = tune::score(plain, plain.test(), "pd_gravity", sets, 1);
  CHECK(tuned[0].transfer->costs == again.costs);
  CHECK(tuned[0].transfer_objective == tune::objective(again, plain.cvar_level()));
  CHECK(tuned[0].transfer->objective_terms == again.objective_terms);
  // ... and the tune's own test scores are those under the conditions: a 500 Hz loop differs from the continuous one.
  CHECK(tuned[0].test_tuned.objective_terms != again.objective_terms);

  const tune::TuneInfo info = tune::tune_info(plan, "test", o.budget, o.seed);
  const auto j = nlohmann::json::parse(tune::tune_summary_json(info, tuned));
  CHECK(j["conditions"].size() == 5);
  CHECK(j["laws"][0]["transfer"]["test_objective"].get<double>() == tuned[0].transfer_objective);
  std::ostringstream table;
  tune::print_tune_table(table, info, tuned);
  CHECK(table.str().find("transfer: each law's tuned gains") != std::string::npos);
  CHECK(table.str().find("every run under tune.conditions") != std::string::npos);
}
