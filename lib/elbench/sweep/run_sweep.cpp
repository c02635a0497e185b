#include "elbench/sweep/run_sweep.hpp"
#include "elbench/sweep/sweep_memory.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <set>
#include <tuple>
#include <sstream>
#include <stdexcept>

#include "elbench/base/read_file.hpp"
#include "elbench/experiment/run_cells.hpp"
#include "elbench/io/atomic_output.hpp"
#include "elbench/io/json_summary.hpp"
#include "elbench/scenario/scenario_error.hpp"
#include "elbench/sweep/sweep_plan.hpp"
#include "elbench/study/ensemble.hpp"
#include "elbench/study/run_study.hpp"
#include "elbench/io/build_json.hpp"

namespace elbench::sweep {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;


using experiment::Row;

/// `base` at replica `k`.
Row at_replica(Row base, long k) {
  base.replica = k;
  return base;
}

Row base_row(const sweep::SweepPlan& plan, long run, long grid) {
  Row base;
  base.run = run;
  base.grid = grid;
  base.grid_values = plan.grid_values(static_cast<std::size_t>(grid));
  base.drawn = plan.drawn_values(run);
  return base;
}

/// A unit's cells: its scenario variant's replicas × the controllers. A
/// variant the scenario refuses has none; its rows are invalid, naming why.
std::vector<experiment::Cell> cells_of_unit(const sweep::SweepPlan& plan, const std::vector<std::string>& controllers,
                                            long run, long grid, int dofs, std::vector<Row>& rows) {
  std::vector<experiment::Cell> cells;
  try {
    const scenario::Scenario s = plan.scenario(run, static_cast<std::size_t>(grid));
    if (s.dofs() != dofs) {
      throw scenario::ScenarioError(s.name, "plant", "a sweep must keep the joint count (" + std::to_string(dofs) +
                                                         "), this draw has " + std::to_string(s.dofs()));
    }
    for (long k = 0; k < plan.replicas(); ++k) {
      auto replica = std::make_shared<const scenario::Scenario>(
          study::replica_of(s, static_cast<int>(k), study::kDefaultPerturbation));
      for (auto& spec : study::select_controllers(*replica, controllers)) {
        cells.push_back({replica, std::move(spec), static_cast<int>(k), ""});
      }
    }
  } catch (const scenario::ScenarioError& e) {
    const Row base = base_row(plan, run, grid);
    for (long k = 0; k < plan.replicas(); ++k) {
      for (const auto& name : controllers) rows.push_back(experiment::invalid_row(at_replica(base, k), name, e.what(), dofs));
    }
    cells.clear();
  }
  return cells;
}

Json info_json(const SweepInfo& i) {
  return {{"scenario", i.scenario}, {"dofs", i.dofs}, {"runs", i.runs}, {"replicas", i.replicas}, {"seed", i.seed},
          {"grid_points", i.grid_points},
          {"grid_paths", i.grid_paths}, {"draw_paths", i.draw_paths}, {"controllers", i.controllers},
          {"reference", i.reference}};
}

/// A whole number from a marker: converting a JSON float such as 1e300 to an
/// integer type would be undefined behaviour, so anything else is refused.
long whole(const Json& j, const char* key) {
  const Json& v = j.at(key);
  // No std::abs: of LLONG_MIN it is undefined.
  constexpr long long kMost = 1000000000000LL;
  if (!v.is_number_integer() || (v.is_number_unsigned() && v.get<std::uint64_t>() > static_cast<std::uint64_t>(kMost)) ||
      (!v.is_number_unsigned() && (v.get<long long>() > kMost || v.get<long long>() < -kMost))) {
    throw std::runtime_error(std::string("a shard marker's '") + key + "' is not a whole number of sensible size");
  }
  return static_cast<long>(v.get<long long>());
}

SweepInfo info_from(const Json& j) {
  SweepInfo i;
  i.scenario = j.at("scenario");
  i.dofs = static_cast<int>(std::clamp(whole(j, "dofs"), -1L, 1000L));  // bounded by kMaxJoints below
  i.runs = whole(j, "runs");
  i.replicas = whole(j, "replicas");
  if (!j.at("seed").is_number_unsigned()) throw std::runtime_error("a shard marker's 'seed' is not a whole number >= 0");
  i.seed = j.at("seed").get<std::uint64_t>();
  i.grid_points = whole(j, "grid_points");
  i.grid_paths = j.at("grid_paths").get<std::vector<std::string>>();
  i.draw_paths = j.at("draw_paths").get<std::vector<std::string>>();
  i.controllers = j.at("controllers").get<std::vector<std::string>>();
  i.reference = j.value("reference", "");
  // A marker is data from disk: its sizes bound what is read and computed.
  if (i.dofs < 1 || i.dofs > kMaxJoints || i.runs < 1 || i.runs > 1000000 || i.replicas < 1 || i.replicas > 1000 ||
      i.grid_points < 1 ||
      static_cast<double>(i.grid_points) * static_cast<double>(i.runs) * static_cast<double>(i.replicas) >
          sweep::kMaxUnits ||
      i.controllers.empty() ||
      i.controllers.size() > 1000) {
    throw std::runtime_error("a shard marker with impossible sizes (joints, runs, grid points or controllers)");
  }
  if (!i.reference.empty() && std::find(i.controllers.begin(), i.controllers.end(), i.reference) == i.controllers.end()) {
    throw std::runtime_error("a shard marker whose reference law '" + i.reference + "' is not one of its controllers");
  }
  return i;
}

/// An empty result table with the sweep's columns: its CSV is runs.csv.
experiment::ResultTable table_of(const SweepInfo& info) { return {info.grid_paths, info.draw_paths, info.dofs, {}}; }

/// A shard's rows are exactly the units it owns, once each, with known
/// verdicts: a merge must not turn a damaged file into a valid-looking result.
void check_shard_rows(const std::vector<Row>& rows, const SweepInfo& info, long shard, long shards,
                      const std::string& file) {
  std::set<std::tuple<long, long, long, std::string>> seen;
  const auto known = [](const Row& r) {
    if (r.end == experiment::kInvalid) return r.constraint.empty();
    const bool verdict = (r.constraint == experiment::kKept && r.violated_joint == 0 && std::isnan(r.violated_at)) ||
                         (r.constraint == experiment::kViolated && r.violated_joint > 0 && !std::isnan(r.violated_at));
    for (const auto e : sim::kEndReasons) {
      if (r.end == sim::to_string(e)) return verdict && !std::isnan(r.end_t);
    }
    return false;
  };
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const Row& r = rows[i];
    const std::string at = file + ":" + std::to_string(i + 2) + ": ";
    if (r.run < 0 || r.run >= info.runs || r.run % shards != shard) {
      throw std::runtime_error(at + "run " + std::to_string(r.run) + " is not one of shard " + std::to_string(shard) +
                               " of " + std::to_string(shards) + " (runs 0.." + std::to_string(info.runs - 1) + ")");
    }
    if (r.grid < 0 || r.grid >= info.grid_points) throw std::runtime_error(at + "grid point " + std::to_string(r.grid) + " out of range");
    if (r.replica < 0 || r.replica >= info.replicas) {
      throw std::runtime_error(at + "replica " + std::to_string(r.replica) + " out of range");
    }
    if (std::find(info.controllers.begin(), info.controllers.end(), r.controller) == info.controllers.end()) {
      throw std::runtime_error(at + "controller '" + r.controller + "' is not one of this sweep's");
    }
    if (!known(r)) {
      throw std::runtime_error(at + "unknown verdicts: end '" + r.end + "', constraint '" + r.constraint + "'");
    }
    if (!seen.emplace(r.run, r.grid, r.replica, r.controller).second) throw std::runtime_error(at + "a duplicate row");
  }
  const long owned = info.runs > shard ? (info.runs - 1 - shard) / shards + 1 : 0;
  const long expected = owned * info.grid_points * info.replicas * static_cast<long>(info.controllers.size());
  if (static_cast<long>(rows.size()) != expected) {
    throw std::runtime_error(file + ": " + std::to_string(rows.size()) + " rows, the shard owns " + std::to_string(expected));
  }
}

/// Whether a shard's CSV is the one its marker was written for.
bool matches_marker(const fs::path& csv, const Json& marker) {
  std::error_code ec;
  if (!fs::is_regular_file(csv, ec)) return false;
  return marker.contains("sha256") && marker["sha256"] == io::sha256_hex(read_regular_file(csv));
}

Json provenance() {
  return io::build_json();
}

std::string shard_stem(long k, long n) { return "shard-" + std::to_string(k) + "-of-" + std::to_string(n); }

/// runs.csv and summary.json, then meta.json last with both files' SHA-256:
/// the completion marker. A crash between the renames leaves a meta.json
/// whose checksums do not match, which readers (scripts/plot) refuse.
void write_outputs(const fs::path& dir, SweepResult& r, Json meta) {
  r.summary = summarize(r.info, r.table.rows);
  const std::string runs = r.table.csv(), summary = summary_json(r.info, r.summary);
  io::write_file_atomically(dir / "runs.csv", runs);
  io::write_file_atomically(dir / "summary.json", summary);
  meta["sha256"] = {{"runs.csv", io::sha256_hex(runs)}, {"summary.json", io::sha256_hex(summary)}};
  io::write_file_atomically(dir / "meta.json", meta.dump(2) + "\n");
}

}  // namespace

SweepInfo sweep_info(const sweep::SweepPlan& plan, const SweepOptions& o) {
  SweepInfo info;
  info.scenario = plan.name();
  info.runs = plan.runs();
  info.replicas = plan.replicas();
  info.dofs = plan.dofs();
  info.seed = plan.seed();
  info.grid_points = static_cast<long>(plan.grid_points());
  for (const auto& a : plan.grid()) info.grid_paths.push_back(a.path);
  for (const auto& d : plan.draws()) info.draw_paths.push_back(d.path);
  info.controllers = o.only.empty() ? plan.controller_names() : o.only;
  // The first controller is the reference anyway: such a sweep is the one without --against.
  info.reference = o.against == info.controllers.front() ? "" : o.against;
  return info;
}

SweepResult run_sweep(const sweep::SweepPlan& plan, const SweepOptions& o) {
  const auto start = std::chrono::steady_clock::now();
  SweepResult result;
  result.info = sweep_info(plan, o);
  result.table = table_of(result.info);
  const SweepInfo& info = result.info;
  // The whole sweep's rows, a shard's too: its merge will hold them all.
  check_sweep_memory(info);

  const fs::path dir(o.out_dir);
  io::make_output_folder(dir, "sweep");  // a read-only folder fails now, not after the work
  const bool sharded = o.shards > 1;
  const fs::path marker = dir / (shard_stem(o.shard, o.shards) + ".json");
  if (sharded && fs::exists(marker)) {
    const fs::path csv = dir / (shard_stem(o.shard, o.shards) + ".csv");
    // A marker of another sweep, or a damaged one, is not read further: the
    // shard just runs again and writes its own.
    const auto done_already = [&] {
      try {
        const Json m = Json::parse(read_regular_file(marker));
        if (m.value("fingerprint", "") != o.fingerprint) return false;
        const SweepInfo done = info_from(m.at("info"));
        return done.controllers == info.controllers && done.reference == info.reference && matches_marker(csv, m);
      } catch (const std::exception&) {
        return false;
      }
    };
    if (done_already()) {
      result.skipped = true;
      return result;
    }
  }

  // Units of work: (run, grid point), runs of this shard only.
  std::vector<std::pair<long, long>> units;
  for (long i = o.shard; i < plan.runs(); i += o.shards) {
    for (long g = 0; g < info.grid_points; ++g) units.emplace_back(i, g);
  }
  std::vector<std::vector<Row>> out(units.size());
  io::Progress progress("runs", units.size(), o.progress, std::cerr);
  const std::size_t n_threads = thread_count(o.threads, units.size());
  experiment::CellLoop loop;
  loop.threads = o.threads;
  loop.cancel = o.cancel;
  loop.on_group_done = [&] { progress.step(); };
  // A law that throws (a plugin's or a Python law's bug) loses its row, not
  // the sweep: recorded as invalid, naming it.
  loop.record_law_errors = true;
  experiment::run_cells(
      units.size(),
      [&](std::size_t u) {
        return cells_of_unit(plan, info.controllers, units[u].first, units[u].second, info.dofs, out[u]);
      },
      [&](std::size_t u, std::size_t, const experiment::Cell& cell, experiment::CellOutcome&& outcome) {
        const Row base = base_row(plan, units[u].first, units[u].second);
        if (outcome.law_error.empty()) {
          out[u].push_back(experiment::row_of(at_replica(base, cell.replica), outcome.run, info.dofs));
        } else {
          const std::string named = "controller '" + cell.law.name + "'";
          const std::string& what = outcome.law_error;
          out[u].push_back(
              experiment::invalid_row(at_replica(base, cell.replica), cell.law.name,
                                  what.rfind(named, 0) == 0 ? what : named + ": " + what, info.dofs));
        }
      },
      loop);
  progress.finish();
  std::size_t total = 0;
  for (const auto& rows : out) total += rows.size();
  result.table.rows.reserve(total);
  for (auto& rows : out) {
    for (auto& r : rows) result.table.rows.push_back(std::move(r));
    std::vector<Row>().swap(rows);  // its moved-from shells, freed as they go: the peak is one copy
  }
  result.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  Json meta = {{"wall_s", result.wall_s}, {"threads", n_threads}, {"units", units.size()},
               {"fingerprint", o.fingerprint}, {"provenance", provenance()}};
  if (!sharded) {
    write_outputs(dir, result, meta);
  } else {
    const std::string csv = result.table.csv();
    io::write_file_atomically(dir / (shard_stem(o.shard, o.shards) + ".csv"), csv);
    // The marker binds the data: a changed, emptied or deleted CSV no longer matches.
    meta["rows"] = result.table.rows.size();
    meta["sha256"] = io::sha256_hex(csv);
    meta["shard"] = o.shard;
    meta["shards"] = o.shards;
    meta["info"] = info_json(info);
    io::write_file_atomically(marker, meta.dump(2) + "\n");  // last: the shard is complete
  }
  return result;
}

SweepResult merge_sweep(const std::vector<std::string>& dirs, const std::string& out_dir) {
  io::check_output_folder(out_dir, "sweep");  // before the shards are read
  SweepResult result;
  std::vector<std::pair<long, fs::path>> shards;  // (index, csv path)
  std::string fingerprint;
  long count = -1;
  for (const auto& d : dirs) {
    if (!fs::is_directory(d)) throw std::runtime_error(d + ": not a directory");
    for (const auto& entry : fs::directory_iterator(d)) {
      const std::string name = entry.path().filename().string();
      if (name.rfind("shard-", 0) != 0 || entry.path().extension() != ".json") continue;
      Json m;
      SweepInfo info;
      long of = 0, index = 0;
      try {  // a marker is data from disk: whatever is wrong with it, its file is named
        m = Json::parse(read_regular_file(entry.path()));
        info = info_from(m.at("info"));
        of = whole(m, "shards");
        index = whole(m, "shard");
      } catch (const std::exception& e) {
        throw std::runtime_error(entry.path().string() + ": a damaged shard marker (remove it and rerun its shard): " +
                                 e.what());
      }
      if (of < 1 || of > 1000000 || index < 0 || index >= of) {
        throw std::runtime_error(entry.path().string() + ": shard " + std::to_string(index) + " of " +
                                 std::to_string(of) + " is impossible");
      }
      if (count < 0) {
        count = of;
        fingerprint = m.value("fingerprint", "");
        result.info = info;
        result.table = table_of(info);
      } else if (m.value("fingerprint", "") != fingerprint || m.at("shards") != count ||
                 info.controllers != result.info.controllers || info.reference != result.info.reference) {
        throw std::runtime_error(entry.path().string() +
                                 ": from another sweep (scenario, overrides, plant file, elbench build, plugins, "
                                 "controllers, --against or shard count differ)");
      }
      fs::path csv = entry.path();
      csv.replace_extension(".csv");
      if (!matches_marker(csv, m)) {
        throw std::runtime_error(csv.string() + ": missing, or changed since its shard marker was written");
      }
      shards.emplace_back(index, csv);
    }
  }
  if (count < 0) throw std::runtime_error("no complete shard (shard-K-of-N.json) in the given directories");
  check_sweep_memory(result.info);  // before the shards are read: their rows are held together
  std::sort(shards.begin(), shards.end());
  for (long k = 0; k < count; ++k) {
    const long found = std::count_if(shards.begin(), shards.end(), [&](const auto& s) { return s.first == k; });
    if (found != 1) {
      throw std::runtime_error("shard " + std::to_string(k) + " of " + std::to_string(count) +
                               (found ? " appears twice" : " is missing or incomplete"));
    }
  }
  for (const auto& [k, csv] : shards) {
    auto rows = result.table.parse(read_regular_file(csv), csv.string());
    check_shard_rows(rows, result.info, k, count, csv.string());
    for (auto& r : rows) result.table.rows.push_back(std::move(r));
  }
  // The order an unsharded run writes: run, grid point, replica, then
  // controller order (stable: each unit's rows are already in that order).
  std::stable_sort(result.table.rows.begin(), result.table.rows.end(), [](const Row& a, const Row& b) {
    return std::tie(a.run, a.grid, a.replica) < std::tie(b.run, b.grid, b.replica);
  });
  io::make_output_folder(out_dir, "sweep");
  write_outputs(out_dir, result,
                {{"merged_shards", count}, {"fingerprint", fingerprint}, {"provenance", provenance()}});
  return result;
}

}  // namespace elbench::sweep
