// Compares a fresh `elbench run --json` summary with the stored golden one,
// metric by metric with stated tolerances; or (--write) stores a new golden.
//   golden_compare [--across-solvers] [--except NAME]... GOLDEN.json FRESH.json
//   golden_compare --write GOLDEN.json FRESH.json
#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

using Json = nlohmann::ordered_json;

namespace {

/// Relative tolerance per metric, with an absolute floor for values near 0
/// (at most half the golden value, so never accepting 0 for a non-zero one);
/// or, where ratio > 1, the band [golden / ratio, golden × ratio] (which,
/// unlike a relative tolerance of 1, does not accept zero).
struct Tolerance {
  double rel;
  double abs;
  double ratio = 0.0;
};

// Where the numbers come from. Rerunning configs/pick_place.yaml with
// rtol 1e-8 / atol 1e-10 instead of 1e-7 / 1e-9 moved every error metric of
// every controller by < 0.4%, and every torque metric of ablf, asmc,
// pd_gravity and computed_torque by < 0.01%. The proposed law is different:
// in the boundary layer its closed loop bursts now and then (ė jumps by
// ~1 deg/s within 1 ms, τ spikes past 2000 N·m; the bursts are there with
// rk4 at 1e-5 s and dopri5 at rtol 1e-10 too, so they are dynamics, not
// integrator noise). Their timing is chaotic: a round-off-level change
// (cos(θ1+θ2) by the addition theorem) moved its rms_tau by 6% (14% on the
// printed model), tv_tau by 36% and peak_tau by 22%. A golden run repeats
// the same settings, so only round-off differs between builds and CPUs; the
// bars sit above each figure's own sensitivity so they flag changes of the
// model, the laws or the integrator, not of the compiler or libm.
// The bursts reach its velocity errors too: a change of the last bits of
// sin and cos (SLEEF's instead of libm's) moved rms_ed by up to 0.74 %
// (three-link joint 3) and 0.6 % (pick_place), most of the 1 % bar, so its
// rms_ed and peak_ed get 3 %. (Between integrators they move more: peak_ed
// by up to 9.5 % over the 200 draws of sweep_payload; --cross-check says so.)
const char* const kBurstingTorque[] = {"proposed"};

Tolerance tolerance_for(const std::string& type, const std::string& metric, bool across_solvers) {
  // Shares of samples: half a percentage point of them.
  if (metric == "outside_share" || metric == "saturated_share") return {0.0, 0.005};
  // 1 − max |e|/b: the ratio's own 1 % bar, as an absolute share of the
  // bound (a relative bar on a margin near 0 would flag round-off).
  if (metric == "bound_margin") return {0.0, 0.01};
  // The 99th percentile of |τ| is not a burst's size: proposed's moved by
  // < 0.5 % (24.9-25.0 / 21.4 N·m) over dopri5 and cvode_bdf at rtol 1e-7 to
  // 1e-11, while its peak went 785-2857 N·m; it gets the torque bar of the
  // other laws.
  if (metric == "p99_tau") return {0.02, 1e-6};
  // The burst count is a number of the system, but of a chaotic one:
  // proposed's counts 136-145 and 65-71 over dopri5 and cvode_bdf at rtol
  // 1e-7 to 1e-11 and on the URDF plant (a 7-9 % spread), which
  // --across-solvers runs get (10 %, study::cross_check_tolerance). A
  // golden of the same settings differs by round-off only: 5 % or one event,
  // whichever is more (funnel's 4 bursts must stay 3-5; a law with none may
  // show one, not two).
  if (metric == "bursts") return {across_solvers ? 0.10 : 0.05, 1.0};
  const bool torque = metric == "rms_tau" || metric == "peak_tau" || metric == "tv_tau";
  bool bursting = false;
  for (const char* t : kBurstingTorque) bursting = bursting || type == t;
  if (bursting && (metric == "rms_ed_deg" || metric == "peak_ed_deg")) return {0.03, 1e-6};
  if (!torque) return {0.01, 1e-6};  // error metrics and bound use: the 1%
  if (!bursting) return {0.02, 1e-6};
  if (metric == "rms_tau") return {0.25, 1e-6};
  return {0.0, 0.0, 2.0};  // peak and total variation: within a factor of two
}

Json read(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  return Json::parse(in);
}

/// The golden file keeps what the code computes, not when or where it ran.
Json normalised(Json j) {
  j.erase("provenance");
  for (auto& c : j["controllers"]) c.erase("wall_s");
  return j;
}

/// Across solvers (a golden of one integrator, a run by another) the
/// bursting law's torque peak and total variation are not compared: they
/// are the solver-dependent figures --cross-check names (measured: proposed's
/// peak τ1 784.9 N·m by dopri5 against 2602 by cvode_bdf on pick_place).
bool solver_dependent(const std::string& type, const std::string& metric) {
  bool bursting = false;
  for (const char* t : kBurstingTorque) bursting = bursting || type == t;
  return bursting && (metric == "peak_tau" || metric == "tv_tau");
}

/// `excepted`: laws whose figures are not the golden's by design in this
/// comparison (say why where the test names them); they need not be run.
int compare(const Json& golden, const Json& fresh, bool across_solvers, const std::vector<std::string>& excepted) {
  int failures = 0;
  const auto fail = [&](const std::string& what) {
    std::cout << "MISMATCH " << what << "\n";
    ++failures;
  };
  // Controllers by name, in the golden's order: a golden of fewer
  // controllers (one from before a law was added) still guards the ones it
  // has; a fresh controller it lacks is named, not compared.
  std::size_t next = 0;  // fresh position after the last match: the order must hold
  for (const Json& f : fresh["controllers"]) {
    bool known = false;
    for (const Json& g : golden["controllers"]) known = known || g["name"] == f["name"];
    if (!known) std::cout << "note     " << f["name"].get<std::string>() << " is not in the golden: not compared\n";
  }
  for (const Json& g : golden["controllers"]) {
    const std::string name = g["name"];
    if (std::find(excepted.begin(), excepted.end(), name) != excepted.end()) {
      std::cout << "skipped  " << name << " (excepted)\n";
      continue;
    }
    std::size_t i = 0;
    while (i < fresh["controllers"].size() && fresh["controllers"][i]["name"] != g["name"]) ++i;
    if (i == fresh["controllers"].size()) {
      fail(name + ": not in the fresh summary");
      continue;
    }
    if (i < next) fail(name + ": out of the golden's order");
    next = i + 1;
    const Json& f = fresh["controllers"][i];
    bool complete = true;
    for (const char* key : {"name", "constraint", "end", "metrics"}) {
      if (!f.contains(key)) fail(name + ": no '" + key + "' in the fresh summary"), complete = false;
    }
    if (!complete) continue;
    // The two verdicts: words exactly, times to 1 ms (a failure time moves
    // with round-off only where the loop is chaotic, far less than that).
    const auto same = [&](const char* block, const char* key) {
      const Json& a = g[block].value(key, Json()), &b = f[block].value(key, Json());
      if (a != b) fail(name + ": " + block + "." + key + " " + b.dump() + " vs golden " + a.dump());
    };
    const auto near = [&](const char* block, const char* key) {
      const Json& a = g[block].value(key, Json()), &b = f[block].value(key, Json());
      if (a.is_null() != b.is_null() || (!a.is_null() && std::abs(a.get<double>() - b.get<double>()) > 1e-3)) {
        fail(name + ": " + block + "." + key + " " + b.dump() + " vs golden " + a.dump());
      }
    };
    same("end", "reason");
    same("end", "detail");
    same("end", "true_state_inside");
    near("end", "t");
    same("constraint", "space");
    same("constraint", "kept");
    same("constraint", "joint");
    same("constraint", "axis");
    near("constraint", "violated_at");
    // A law that relaxes its constraints: how often (half a percentage point
    // of the samples, as the other shares) and how far (2 %, as torques).
    if (g.contains("relaxation") != f.contains("relaxation")) {
      fail(name + ": a relaxation report in one summary only");
    } else if (g.contains("relaxation")) {
      same("relaxation", "unit");
      const Json &a = g["relaxation"], &b = f["relaxation"];
      for (const char* key : {"share", "peak"}) {
        if (a[key].is_null() || b[key].is_null()) {
          if (a[key] != b[key]) fail(name + ".relaxation." + key + ": null in one summary only");
          continue;
        }
        const double x = a[key], y = b[key];
        const double margin = std::string(key) == "share" ? 0.005 : std::max(1e-9, 0.02 * std::abs(x));
        std::cout << (std::abs(x - y) <= margin ? "ok       " : "") << name << ".relaxation." << key << " = " << y
                  << " (golden " << x << ", allowed ±" << margin << ")\n";
        if (std::abs(x - y) > margin) fail(name + ".relaxation." + key);
      }
    }
    // A task-space run: the joints' verdict beside the tip's, and the tip's
    // errors (mm) held to the joints' error bar (1 %).
    if (g.contains("joint_constraint") != f.contains("joint_constraint") || g.contains("tip") != f.contains("tip")) {
      fail(name + ": a task-space block in one summary only");
    } else if (g.contains("joint_constraint")) {
      same("joint_constraint", "kept");
      same("joint_constraint", "joint");
      near("joint_constraint", "violated_at");
      for (const char* key : {"rms_e_mm", "peak_e_mm"}) {
        const Json &a = g["tip"][key], &b = f["tip"][key];
        if (a.is_null() || b.is_null() || a.size() != b.size()) {
          if (a != b) fail(name + ".tip." + key + ": " + b.dump() + " vs golden " + a.dump());
          continue;
        }
        for (std::size_t k = 0; k < a.size(); ++k) {
          const double x = a[k], y = b[k];
          const double margin = std::max(std::min(1e-6, 0.5 * std::abs(x)), 0.01 * std::abs(x));
          std::cout << (std::abs(x - y) <= margin ? "ok       " : "") << name << ".tip." << key << "[" << k
                    << "] = " << y << " (golden " << x << ", allowed ±" << margin << ")\n";
          if (std::abs(x - y) > margin) fail(name + ".tip." + key + "[" + std::to_string(k) + "]");
        }
      }
    }
    // A metric the code computes and the golden lacks is not guarded: regenerate the golden.
    for (const auto& [metric, fv] : f["metrics"].items()) {
      if (!g["metrics"].contains(metric)) fail(name + "." + metric + ": not in the golden (scripts/update-golden adds it)");
    }
    for (const auto& [metric, gv] : g["metrics"].items()) {
      if (!f["metrics"].contains(metric)) {
        fail(name + "." + metric + ": missing in the fresh summary");
        continue;
      }
      const Json& fv = f["metrics"][metric];
      if (gv.is_null() || fv.is_null()) {
        if (gv.is_null() != fv.is_null()) fail(name + "." + metric + ": null in one summary only");
        continue;
      }
      if (gv.size() != fv.size()) {
        fail(name + "." + metric + ": " + std::to_string(fv.size()) + " joints, golden " + std::to_string(gv.size()));
        continue;
      }
      if (across_solvers && solver_dependent(g["type"], metric)) {
        std::cout << "skipped  " << name << "." << metric << " (solver-dependent)\n";
        continue;
      }
      const Tolerance tol = tolerance_for(g["type"], metric, across_solvers);
      for (std::size_t j = 0; j < gv.size(); ++j) {
        const double a = gv[j], b = fv[j];
        bool ok;
        std::string allowed;
        if (tol.ratio > 1.0) {
          ok = b >= a / tol.ratio && b <= a * tol.ratio;
          allowed = "within [" + std::to_string(a / tol.ratio) + ", " + std::to_string(a * tol.ratio) + "]";
        } else {
          // The floor is for a golden of (about) zero. It never exceeds half the
          // golden's own size, so a metric that drops to zero or flips its sign
          // fails however small it is (a 1e-6 floor let five of the proposed
          // law's 7-joint and PUMA errors, four saturated shares and the PUMA
          // funnel's margins pass at 0, issue 33).
          const double floor = a == 0.0 ? tol.abs : std::min(tol.abs, 0.5 * std::abs(a));
          const double margin = std::max(floor, tol.rel * std::abs(a));
          ok = std::abs(a - b) <= margin;
          allowed = "allowed ±" + std::to_string(margin);
        }
        std::cout << (ok ? "ok       " : "") << name << "." << metric << "[" << j << "] = " << b << " (golden " << a
                  << ", " << allowed << ")\n";
        if (!ok) fail(name + "." + metric + "[" + std::to_string(j) + "]");
      }
    }
  }
  std::cout << (failures ? "golden comparison FAILED: " + std::to_string(failures) + " mismatches\n"
                         : "golden comparison passed\n");
  return failures ? 1 : 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    if (argc == 4 && std::string(argv[1]) == "--write") {
      std::ofstream out(argv[2]);
      out << normalised(read(argv[3])).dump(2) << "\n";
      return out ? 0 : 1;
    }
    bool across_solvers = false;
    std::vector<std::string> excepted;
    int at = 1;
    for (; at < argc - 2; ++at) {
      const std::string option = argv[at];
      if (option == "--across-solvers") {
        across_solvers = true;
      } else if (option == "--except" && at + 1 < argc - 2) {
        excepted.push_back(argv[++at]);
      } else {
        break;
      }
    }
    if (argc < 3 || at != argc - 2) {
      std::cerr << "usage: golden_compare [--across-solvers] [--except NAME]... GOLDEN.json FRESH.json\n";
      return 2;
    }
    return compare(read(argv[argc - 2]), read(argv[argc - 1]), across_solvers, excepted);
  } catch (const std::exception& e) {
    std::cerr << "golden_compare: " << e.what() << "\n";
    return 2;
  }
}
