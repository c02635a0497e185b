// The C++ side of `import elbench` (python/elbench/__init__.py is the API):
// scenarios checked, run and swept by the library, outputs as JSON text
// and trace folders that the Python side turns into dicts and numpy arrays.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <fstream>
#include <sstream>

#include "elbench/control/controller_types.hpp"
#include "elbench/experiment/inputs.hpp"
#include "elbench/io/atomic_output.hpp"
#include "elbench/io/json_summary.hpp"
#include "elbench/scenario/load_scenario.hpp"
#include "elbench/scenario/scenario_error.hpp"
#include "elbench/sweep/sweep_plan.hpp"
#include "elbench/tune/tune_plan.hpp"
#include "elbench/study/run_study.hpp"
#include "elbench/sweep/run_sweep.hpp"
#include "elbench/tune/tune_output.hpp"
#include "elbench/experiment/build.hpp"
#include "interruptible.hpp"
#include "plant_bindings.hpp"
#include "python_controller.hpp"

namespace py = pybind11;
using namespace elbench;

namespace {

/// Validates a scenario (text as read from `file`, or a dict's JSON) with
/// its overrides; raises ValueError with the FILE:LINE:COL message.
void check(const std::string& text, const std::string& file, const std::vector<std::string>& sets) {
  scenario::parse_scenario(text, file, sets);
}

/// Threads for a run: as asked, but one when a law is written in Python and
/// none was asked (every call of it takes the GIL: more threads only queue).
unsigned threads_for(const scenario::Scenario& s, const std::vector<std::string>& only, unsigned threads) {
  if (threads != 0) return threads;
  for (const auto& c : study::select_controllers(s, only)) {
    if (python::is_python_controller(c.type)) return 1;
  }
  return 0;
}

/// Runs the chosen controllers and returns the JSON summary; .npy traces go
/// to csv_dir (an empty folder) when given. Ctrl-C stops it (interruptible).
std::string run_scenario(const std::string& text, const std::string& file, const std::vector<std::string>& sets,
                const std::vector<std::string>& only, const std::string& csv_dir, unsigned threads) {
  return python::interruptible([&](const std::atomic<bool>* cancel) {
    const scenario::Scenario s = scenario::parse_scenario(text, file, sets);
    study::StudyOptions options;
    options.only = only;
    options.csv_dir = csv_dir;
    options.trace.format = metrics::TraceFormat::npy;  // exact, every logged sample, read without parsing
    options.threads = threads_for(s, only, threads);
    options.cancel = cancel;
    const auto runs = study::run_study(s, options);
    return io::json_summary(s, runs, {io::sha256_hex(text), sets, text, "elbench.run(" + file + ")"});
  });
}

/// What a study's results depend on, as the CLI's study_inputs says it: a
/// law written in Python is named (its code cannot be hashed), the
/// library's own parts are not, so the CLI and Python agree on them.
experiment::Inputs study_inputs(const std::string& text, const std::string& file, const std::vector<std::string>& sets) {
  experiment::Inputs in{text, file, sets, {}};
  for (const auto& c : scenario::parse_scenario(text, file, sets).controllers) {
    if (python::is_python_controller(c.type)) in.registered.push_back("python law " + c.type);
  }
  return in;
}

/// Runs the sweep into out_dir (as `elbench sweep`) and returns its summary.json.
std::string sweep_scenario(const std::string& text, const std::string& file, const std::vector<std::string>& sets,
                  const std::string& out_dir, unsigned threads) {
  return python::interruptible([&](const std::atomic<bool>* cancel) {
    const sweep::SweepPlan plan = sweep::SweepPlan::parse(text, file, sets);
    sweep::SweepOptions o;
    o.out_dir = out_dir;
    o.threads = threads_for(scenario::parse_scenario(text, file, sets), {}, threads);
    o.cancel = cancel;
    o.fingerprint = experiment::identity(study_inputs(text, file, sets));  // the CLI's: a resumed sweep must be this one
    sweep::run_sweep(plan, o);
    std::ifstream in(out_dir + "/summary.json");
    std::stringstream summary;
    summary << in.rdbuf();
    return summary.str();
  });
}

/// Tunes the laws into out_dir (as `elbench tune`) and returns its summary.json.
std::string tune_scenario(const std::string& text, const std::string& file, const std::vector<std::string>& sets,
                          const std::string& out_dir, long budget, const std::vector<std::string>& only,
                          unsigned threads, long seed) {
  if (budget < 1 || budget > 10000000) throw py::value_error("budget: must be a whole number from 1 to 10000000");
  if (seed < 0) throw py::value_error("seed: must be >= 0");
  const std::string fingerprint =
      tune::tune_fingerprint(experiment::identity(study_inputs(text, file, sets)), budget, static_cast<std::uint64_t>(seed));
  return python::interruptible([&](const std::atomic<bool>* cancel) {
    const tune::TunePlan plan = tune::TunePlan::parse(text, file, sets);
    tune::TuneOptions o;
    o.budget = budget;
    o.seed = static_cast<std::uint64_t>(seed);
    o.threads = threads;
    o.only = only;
    o.cancel = cancel;
    io::make_output_folder(out_dir, "tune");  // made before the work, as a sweep's
    o.journal_dir = out_dir;
    o.fingerprint = fingerprint;
    const auto tunings = tune::tune(plan, o);
    std::string command =
        "elbench.tune(" + file + ", budget=" + std::to_string(budget) + ", seed=" + std::to_string(seed) + ")";
    const tune::TuneInfo info = tune::tune_info(plan, command, budget, o.seed);
    tune::write_tune_outputs(out_dir, info, tunings, plan.train().dofs());
    return tune::tune_summary_json(info, tunings);
  });
}

}  // namespace

PYBIND11_MODULE(_elbench, m) {
  m.doc() = "elbench's library, for the Python API in elbench/__init__.py";
  py::register_exception<scenario::ScenarioError>(m, "ScenarioError", PyExc_ValueError);
  m.attr("version") = experiment::this_build().version;
  m.def("read_scenario_file", &scenario::read_scenario_file, "the scenario file's text (checked: UTF-8, a text file)");
  m.def("check", &check);
  m.def("run", &run_scenario);
  m.def("sweep", &sweep_scenario);
  m.def("tune", &tune_scenario);
  m.def("register_controller", &python::register_controller);
  // Before Python cuts its threads down at exit, the work in flight stops.
  py::module_::import("atexit").attr("register")(py::cpp_function(&python::stop_work_in_flight));
  python::bind_plant(m);
  python::bind_law_model(m);
}
