#include "elbench/tune/budget_curve.hpp"

#include <algorithm>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "elbench/io/text_cells.hpp"
#include "elbench/io/text_rows.hpp"
#include "elbench/stats/sample_quantile.hpp"

namespace elbench::tune {

std::optional<std::size_t> stable_budget(const std::vector<std::vector<stats::Interval>>& ranks) {
  for (std::size_t k = 0; k + 1 < ranks.size(); ++k) {
    bool holds = true;
    for (std::size_t l = 0; l < ranks[k].size() && holds; ++l) {
      const stats::Interval& at = ranks[k][l];
      if (at.n == 0) return std::nullopt;  // no interval to hold it to
      for (std::size_t j = k + 1; j < ranks.size() && holds; ++j) {
        const double later = ranks[j][l].estimate;
        holds = at.lo <= later && later <= at.hi;
      }
    }
    if (holds) return k;
  }
  return std::nullopt;
}

BudgetPoint budget_point(const TuneInfo& info, const std::vector<LawTuning>& tunings) {
  BudgetPoint p;
  p.budget = info.budget;
  const auto ranking = ranking_of(info, tunings);
  std::vector<double> medians;
  for (const LawTuning& t : tunings) {
    std::vector<double> v;
    for (const SeedSearch& s : t.searches) v.push_back(s.test_objective);
    medians.push_back(stats::median(v));
  }
  p.median_test = medians;
  if (ranking) {
    p.rank = ranking->rank;
  } else {  // one search per law (or one law): the ranks of the medians, without intervals
    for (std::size_t l = 0; l < medians.size(); ++l) {
      double place = 1.0;
      for (std::size_t o = 0; o < medians.size(); ++o) {
        place += o == l ? 0.0 : medians[o] < medians[l] ? 1.0 : medians[o] == medians[l] ? 0.5 : 0.0;
      }
      p.rank.push_back({place, place, place, 0});
    }
  }
  return p;
}

BudgetCurve budget_curve(std::vector<std::string> laws, std::vector<BudgetPoint> points, double test_floor) {
  BudgetCurve c{std::move(laws), std::move(points), test_floor, std::nullopt};
  std::vector<std::vector<stats::Interval>> ranks;
  for (const BudgetPoint& p : c.points) ranks.push_back(p.rank);
  c.stable_from = stable_budget(ranks);
  return c;
}

namespace {

std::string rank_text(const stats::Interval& r) {
  char text[48];
  if (r.n == 0) {
    std::snprintf(text, sizeof text, "%.1f", r.estimate);
  } else {
    std::snprintf(text, sizeof text, "%.1f [%.1f, %.1f]", r.estimate, r.lo, r.hi);
  }
  return text;
}

}  // namespace

void print_budget_curve(std::ostream& out, const BudgetCurve& curve, const std::string& objective) {
  out << "\n"
      << io::wrapped("budget curve: each budget its own searches; per law the median test objective (the worst "
                     "joint's " + objective + ", CVaR over the test draws) and its rank [95 %] at each budget",
                     io::kTerminalWidth, 2, false)
      << "\n";
  std::vector<double> values;
  for (const BudgetPoint& p : curve.points) {
    for (const double v : p.median_test) {
      if (v < curve.test_floor) values.push_back(v);
    }
  }
  const io::ColumnFormat format(values, 3, 10);
  std::vector<std::vector<std::string>> rows{{"law"}};
  for (const BudgetPoint& p : curve.points) rows.front().push_back(std::to_string(p.budget) + " simulations");
  for (std::size_t l = 0; l < curve.laws.size(); ++l) {
    std::vector<std::string> row{curve.laws[l]};
    for (const BudgetPoint& p : curve.points) {
      const double v = p.median_test[l];
      row.push_back((v < curve.test_floor ? format(v) : std::string("infeasible")) + "  " + rank_text(p.rank[l]));
    }
    rows.push_back(std::move(row));
  }
  io::print_text_rows(out, rows);
  std::string verdict;
  if (curve.points.size() < 2 || curve.laws.empty()) {
    verdict = "one budget (or no law): no curve";
  } else if (curve.points.front().rank.front().n == 0) {
    verdict = "no rank intervals (they need two laws or more, and tune.seeds 2 or more): stability not judged";
  } else if (curve.stable_from) {
    verdict = "the ranking holds from " + std::to_string(curve.points[*curve.stable_from].budget) +
              " simulations: at every larger budget each law's rank lies inside the interval it had there";
  } else {
    verdict = "the ranking holds at no budget below the largest (" + std::to_string(curve.points.back().budget) +
              "): some law's rank at a larger budget leaves the interval it had at each smaller one";
  }
  out << io::wrapped(verdict, io::kTerminalWidth, 2, false) << "\n";
}

std::string budget_curve_json(const BudgetCurve& curve, const std::string& objective) {
  nlohmann::json budgets = nlohmann::json::array(), laws = nlohmann::json::array();
  for (const BudgetPoint& p : curve.points) budgets.push_back(p.budget);
  for (std::size_t l = 0; l < curve.laws.size(); ++l) {
    nlohmann::json medians = nlohmann::json::array(), ranks = nlohmann::json::array();
    for (const BudgetPoint& p : curve.points) {
      medians.push_back(p.median_test[l]);
      const stats::Interval& r = p.rank[l];
      ranks.push_back(r.n ? nlohmann::json{{"estimate", r.estimate}, {"interval_95", {r.lo, r.hi}}}
                          : nlohmann::json{{"estimate", r.estimate}, {"interval_95", nullptr}});
    }
    laws.push_back({{"law", curve.laws[l]}, {"median_test_objective", medians}, {"rank", ranks}});
  }
  const nlohmann::json stable =
      curve.stable_from ? nlohmann::json(curve.points[*curve.stable_from].budget) : nlohmann::json(nullptr);
  const nlohmann::json j = {{"budget_curve",
                             {{"objective", objective},
                              {"budgets_simulations", budgets},
                              {"infeasible_at_or_above", curve.test_floor},
                              {"laws", laws},
                              {"stable_from_simulations", stable}}}};
  return j.dump(2) + "\n";
}

}  // namespace elbench::tune
