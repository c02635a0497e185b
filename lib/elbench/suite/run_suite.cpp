#include "elbench/suite/run_suite.hpp"

#include "elbench/io/text_cells.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "elbench/base/exact_text.hpp"
#include "elbench/base/printable.hpp"
#include "elbench/base/read_file.hpp"
#include "elbench/base/units.hpp"
#include "elbench/experiment/run_cells.hpp"
#include "elbench/io/atomic_output.hpp"
#include "elbench/io/text_cells.hpp"
#include "elbench/io/json_summary.hpp"
#include "elbench/sweep/sweep_plan.hpp"
#include "elbench/study/ensemble.hpp"
#include "elbench/io/build_json.hpp"

namespace elbench::suite {
namespace {

using nlohmann::json;

/// What the ranking reads of a cell's JSON summary (fresh or cached alike):
/// its verdicts, and the worst joint's value of every metric of the schema.
void read_cell(const std::string& text, const tune::TorqueBudgets& budgets, CellResult& cell) {
  const json j = json::parse(text);
  const json& c = j.at("controllers").at(0);
  cell.kept = c.at("constraint").value("kept", false);
  cell.end = c.at("end").value("reason", "");
  cell.end_t = c.at("end").value("t", 0.0);
  const auto per_joint = [&](const char* key) {
    std::vector<double> out;
    const auto v = c.at("metrics").find(key);
    if (v == c.at("metrics").end() || !v->is_array()) return out;
    for (const auto& x : *v) out.push_back(x.is_number() ? x.get<double>() : std::numeric_limits<double>::quiet_NaN());
    return out;
  };
  cell.p99_tau = per_joint("p99_tau");
  cell.rms_tau = per_joint("rms_tau");
  // Within a budget: every joint's figure at most its budget (a figure the run lacks is within none).
  const auto within = [](const std::optional<Vector>& budget, const std::vector<double>& values) {
    if (!budget) return true;
    if (values.size() != static_cast<std::size_t>(budget->size())) return false;
    for (std::size_t i = 0; i < values.size(); ++i) {
      if (!(values[i] <= (*budget)[static_cast<Eigen::Index>(i)])) return false;
    }
    return true;
  };
  // A run the stop rule ended over a budget has partial figures: over it, whatever they say. One that
  // ended early otherwise (at a violation, a step floor) has partial figures too: whether the whole run
  // would have kept within the budgets is not known.
  if (cell.end == "stopped_over_budget") {
    cell.within_budget = false;
  } else if (cell.end != "completed") {
    cell.within_budget = std::nullopt;
  } else {
    cell.within_budget = within(budgets.p99, cell.p99_tau) && within(budgets.rms, cell.rms_tau);
  }
  cell.feasible = cell.kept && cell.end == "completed" && cell.within_budget.value_or(false);
  cell.worst.assign(metrics::kMetricCount, std::numeric_limits<double>::quiet_NaN());
  for (int m = 0; m < metrics::kMetricCount; ++m) {
    const auto v = c.at("metrics").find(metrics::kMetrics[m].json_key);
    if (v == c.at("metrics").end() || !v->is_array()) continue;
    std::vector<double> joints;
    for (const auto& x : *v) joints.push_back(x.is_number() ? x.get<double>() : std::numeric_limits<double>::quiet_NaN());
    cell.worst[static_cast<std::size_t>(m)] = experiment::Objective::worst_of(joints);
  }
}

/// A cell's run ends where it is decided infeasible, as the ranking takes
/// it: where the true arm leaves its bound or a torque budget is broken.
experiment::StopRule stop_rule(const suite::SuiteScenario& scenario) {
  experiment::StopRule rule;
  rule.at_violation = true;
  rule.torque_p99 = scenario.budgets.p99;
  rule.torque_rms = scenario.budgets.rms;
  return rule;
}

/// A cell's file: its run's JSON summary with "cell": {key, sha256}, the
/// SHA-256 of the file's JSON without that sha256. It catches a damaged,
/// edited or swapped file, not a forged one: a cache is trusted as far as
/// its folder is.
std::string cell_file_text(const std::string& summary, const std::string& key) {
  nlohmann::ordered_json j = nlohmann::ordered_json::parse(summary);
  j["cell"] = {{"key", key}};
  j["cell"]["sha256"] = io::sha256_hex(j.dump());
  return j.dump(1) + "\n";
}

/// The summary in a cell's file, verified: throws std::runtime_error naming
/// `path` when it is not JSON, is another cell's (its key is not `key`:
/// swapped or copied), or does not match its checksum (edited or damaged).
std::string verified_cell(const std::filesystem::path& path, const std::string& key) {
  const std::string remove = " (remove it and rerun to run it again)";
  nlohmann::ordered_json j;
  try {
    j = nlohmann::ordered_json::parse(read_regular_file(path));
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(path.string() + ": a damaged cell" + remove + ": " + e.what());
  }
  const auto* cell = j.is_object() && j.contains("cell") && j["cell"].is_object() ? &j["cell"] : nullptr;
  if (!cell || !(*cell).contains("key") || (*cell)["key"] != key) {
    throw std::runtime_error(path.string() + ": another cell's result (its key is not its name's: swapped or copied)" + remove);
  }
  const auto sum = (*cell).contains("sha256") ? (*cell)["sha256"] : nlohmann::ordered_json();
  j["cell"].erase("sha256");
  if (!sum.is_string() || sum.get<std::string>() != io::sha256_hex(j.dump())) {
    throw std::runtime_error(path.string() + ": a cell whose checksum does not match (edited or damaged)" + remove);
  }
  return j.dump();
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

json finite_or_null(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

/// Each scenario's torque budgets: where they come from and their values.
json budgets_json(const suite::SuitePlan& plan) {
  json out = json::array();
  const auto values = [](const std::optional<Vector>& v) {
    return v ? json(std::vector<double>(v->data(), v->data() + v->size())) : json(nullptr);
  };
  for (const auto& s : plan.scenarios) {
    out.push_back({{"source", s.budgets.source}, {"p99_tau", values(s.budgets.p99)}, {"rms_tau", values(s.budgets.rms)}});
  }
  return out;
}

/// The families and each one's scenarios (indices into "scenarios").
json families_json(const suite::SuitePlan& plan) {
  json out = json::array();
  const auto index = plan.family_index();
  const auto names = plan.families();
  for (std::size_t f = 0; f < names.size(); ++f) {
    json members = json::array();
    for (std::size_t s = 0; s < index.size(); ++s) {
      if (index[s] == f) members.push_back(s);
    }
    out.push_back({{"name", names[f]}, {"scenarios", members}});
  }
  return out;
}

}  // namespace

SuiteResult run_suite(const suite::SuitePlan& plan, const SuiteOptions& options) {
  const std::filesystem::path cells_dir = std::filesystem::path(options.out_dir) / "cells";
  std::filesystem::create_directories(cells_dir);
  SuiteResult out;
  std::string registered;
  for (const std::string& part : options.registered) registered += std::string("\0registered\0", 12) + part;
  for (std::size_t s = 0; s < plan.scenarios.size(); ++s) {
    for (std::size_t l = 0; l < plan.controllers.size(); ++l) {
      const std::string identity =
          suite::cell_identity(plan.scenarios[s].text, plan.scenarios[s].file, plan.scenarios[s].scenario.plant_file,
                               plan.controllers[l]) +
          std::string("\0stop\0", 6) + stop_rule(plan.scenarios[s]).identity();
      for (int r = 0; r < plan.replicas; ++r) {
        CellResult cell;
        cell.scenario = s;
        cell.law = l;
        cell.replica = r;
        cell.key = io::sha256_hex(identity + std::string("\0replica\0", 9) + std::to_string(r) +
                                  std::string("\0perturbation\0", 14) + exact_text(plan.perturbation_deg) +
                                  std::string("\0elbench\0", 9) + experiment::build_stamp() + registered);
        out.cells.push_back(cell);
      }
    }
  }
  std::vector<std::size_t> pending;
  for (std::size_t i = 0; i < out.cells.size(); ++i) {
    const std::filesystem::path file = cells_dir / (out.cells[i].key + ".json");
    std::error_code ec;
    if (!std::filesystem::exists(std::filesystem::symlink_status(file, ec))) {
      if (static_cast<long>(i % static_cast<std::size_t>(options.shards)) == options.shard) {
        pending.push_back(i);
      } else {
        ++out.missing;
      }
      continue;
    }
    const std::string text = verified_cell(file, out.cells[i].key);
    try {
      read_cell(text, plan.scenarios[out.cells[i].scenario].budgets, out.cells[i]);
    } catch (const json::exception& e) {  // verified, so written by another elbench
      throw std::runtime_error(file.string() + ": a damaged cell (remove it and rerun to run it again): " + e.what());
    }
    out.cells[i].reused = true;
  }
  io::Progress progress("cells", pending.size(), options.progress, std::cerr);
  experiment::CellLoop loop;
  loop.threads = options.threads;
  loop.on_group_done = [&] { progress.step(); };
  experiment::run_cells(
      pending.size(),
      [&](std::size_t k) {
        const CellResult& cell = out.cells[pending[k]];
        auto s = std::make_shared<const scenario::Scenario>(study::replica_of(
            plan.scenarios[cell.scenario].scenario, cell.replica, plan.perturbation_deg / kDegPerRad));
        auto spec = study::select_controllers(*s, {plan.controllers[cell.law]}).front();
        return std::vector<experiment::Cell>{
            {std::move(s), std::move(spec), cell.replica, "", stop_rule(plan.scenarios[cell.scenario])}};
      },
      [&](std::size_t k, std::size_t, const experiment::Cell& c, experiment::CellOutcome&& outcome) {
        CellResult& cell = out.cells[pending[k]];
        const suite::SuiteScenario& source = plan.scenarios[cell.scenario];
        const std::string text = io::json_summary(*c.scenario, {outcome.run},
                                                  {io::sha256_hex(source.text), {}, "",
                                                   "elbench suite, replica " + std::to_string(cell.replica)});
        io::write_file_atomically(cells_dir / (cell.key + ".json"), cell_file_text(text, cell.key));
        read_cell(text, source.budgets, cell);
      },
      loop);
  progress.finish();
  out.ran = static_cast<long>(pending.size());
  out.reused = static_cast<long>(out.cells.size() - pending.size()) - out.missing;
  return out;
}

std::vector<experiment::Objective> compared_metrics(const suite::SuitePlan& plan) {
  std::vector<experiment::Objective> out{{metrics::rms_e}, {metrics::peak_e}, {metrics::rms_tau}};
  if (std::none_of(out.begin(), out.end(), [&](const auto& o) { return o.metric == plan.metric.metric; })) {
    out.push_back(plan.metric);
  }
  return out;
}

ScoreTable score_table(const suite::SuitePlan& plan, const SuiteResult& result, const experiment::Objective& metric) {
  const auto m = static_cast<std::size_t>(metric.metric);
  ScoreTable scores(plan.scenarios.size(), std::vector<double>(plan.controllers.size()));
  for (std::size_t s = 0; s < plan.scenarios.size(); ++s) {
    for (std::size_t l = 0; l < plan.controllers.size(); ++l) {
      std::vector<double> values;
      for (const CellResult& c : result.cells) {
        if (c.scenario != s || c.law != l) continue;
        values.push_back(c.feasible && std::isfinite(c.worst[m]) ? c.worst[m] : std::numeric_limits<double>::infinity());
      }
      scores[s][l] = median(values);  // +inf once half the replicas failed
    }
  }
  return scores;
}

std::vector<double> profile_taus() {
  std::vector<double> t;
  for (int k = 0; k <= 60; ++k) t.push_back(std::pow(10.0, 3.0 * k / 60.0));
  return t;
}

std::string suite_summary_json(const suite::SuitePlan& plan, const SuiteResult& result) {
  json scenarios = json::array();
  for (const auto& s : plan.scenarios) scenarios.push_back(s.file);
  json scores = json::object(), by_metric = json::object();
  for (const auto& metric : compared_metrics(plan)) {
    const ScoreTable t = score_table(plan, result, metric);
    json rows = json::array();
    for (const auto& row : t) {
      json r = json::array();
      for (const double v : row) r.push_back(finite_or_null(v));
      rows.push_back(r);
    }
    scores[metric.key()] = rows;
    by_metric[metric.key()] = rank_laws(t, plan.family_index()).mean_rank;
  }
  const ScoreTable t = score_table(plan, result, plan.metric);
  const Ranking r = rank_laws(t, plan.family_index());
  const auto taus = profile_taus();
  json cells = json::array();
  for (const auto& c : result.cells) {
    cells.push_back({{"scenario", c.scenario}, {"law", c.law}, {"replica", c.replica}, {"key", c.key},
                     {"reused", c.reused}, {"feasible", c.feasible}, {"kept", c.kept}, {"end", c.end}, {"end_t", c.end_t},
                     {"within_budget", c.within_budget ? json(*c.within_budget) : json(nullptr)}});
  }
  const json j = {{"suite", plan.name},
                  {"metric", plan.metric.key()},
                  {"replicas", plan.replicas},
                  {"scenarios", scenarios},
                  {"laws", plan.controllers},
                  {"ran", result.ran},
                  {"reused", result.reused},
                  {"scores", scores},
                  {"families", families_json(plan)},
                  {"torque_budgets", budgets_json(plan)},
                  {"ranking", {{"mean_rank", r.mean_rank},
                               {"interval_95", {r.lo, r.hi}},
                               {"wins", r.wins},
                               {"probability_of_improvement",
                                {{"estimate", r.improvement}, {"lo", r.improvement_lo}, {"hi", r.improvement_hi}}}}},
                  {"profile", {{"tau", taus}, {"rho", performance_profile(t, taus, plan.family_index())}}},
                  {"mean_rank_by_metric", by_metric},
                  {"cells", cells},
                  {"provenance", io::build_json()}};
  return j.dump(2) + "\n";
}

void print_suite_table(std::ostream& out, const suite::SuitePlan& plan, const SuiteResult& result) {
  const ScoreTable t = score_table(plan, result, plan.metric);
  const Ranking r = rank_laws(t, plan.family_index());
  const auto rho = performance_profile(t, {1.0, 2.0, 10.0}, plan.family_index());
  const std::vector<experiment::Objective> compared = compared_metrics(plan);
  std::vector<Ranking> by;
  std::string by_names;
  for (const auto& metric : compared) {
    by.push_back(rank_laws(score_table(plan, result, metric), plan.family_index()));
    by_names += (by_names.empty() ? "" : " / ") + metric.key();
  }
  out << io::wrapped(plan.name + ": " + std::to_string(plan.controllers.size()) + " laws on " +
                         std::to_string(plan.scenarios.size()) + " scenarios, " + std::to_string(plan.replicas) +
                         " replica(s); ranked by the worst joint's " + plan.metric.key() +
                         " (a law that left its bound or stopped ranks last)",
                     io::kTerminalWidth, 2, false)
      << "\n";
  std::string families;
  const auto index = plan.family_index();
  const auto names = plan.families();
  for (std::size_t f = 0; f < names.size(); ++f) {
    const auto n = std::count(index.begin(), index.end(), f);
    // A family is named after a file the suite names: control characters escaped.
    families += (f ? ", " : "") + printable(names[f]) + (n > 1 ? " (" + std::to_string(n) + " scenarios)" : "");
  }
  long unbudgeted = 0;
  for (const auto& sc : plan.scenarios) unbudgeted += sc.budgets.source == "none";
  out << io::wrapped("task families, each weighing as one in the ranks and their intervals (families resampled, then "
                     "scenarios in them): " + families,
                     io::kTerminalWidth, 2, false)
      << "\n"
      << io::wrapped("a cell is feasible when the true arm kept its bound, the run completed, and every joint's p99 "
                     "and RMS |tau| are within the scenario's torque budgets (its tune: block's, else its torque "
                     "limit); " + std::to_string(unbudgeted) + " of " + std::to_string(plan.scenarios.size()) +
                         " scenarios state none",
                     io::kTerminalWidth, 2, false)
      << "\ncells: " << result.ran << " run, " << result.reused << " reused\n\n"
      << std::left << std::setw(18) << "law" << std::setw(22) << "mean rank [95 %]" << std::setw(8) << "best"
      << std::setw(8) << "rho(2)" << std::setw(9) << "rho(10)" << "mean rank by " << by_names << "\n";
  std::vector<std::size_t> order(plan.controllers.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return r.mean_rank[a] < r.mean_rank[b]; });
  const auto f = [](double v, int d) {
    std::ostringstream s;
    s << std::fixed << std::setprecision(d) << v;
    return s.str();
  };
  for (const std::size_t l : order) {
    out << std::setw(18) << plan.controllers[l]
        << std::setw(22) << (f(r.mean_rank[l], 2) + " [" + f(r.lo[l], 2) + ", " + f(r.hi[l], 2) + "]")
        << std::setw(8) << f(rho[l][0], 2) << std::setw(8) << f(rho[l][1], 2) << std::setw(9) << f(rho[l][2], 2);
    for (std::size_t k = 0; k < by.size(); ++k) out << (k ? " / " : "") << f(by[k].mean_rank[l], 2);
    out << "\n";
  }
}

}  // namespace elbench::suite
