#include "elbench/experiment/run_cell.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <optional>
#include <stdexcept>

#include "elbench/metrics/csv_trace.hpp"
#include "elbench/sim/log_grid.hpp"
#include "elbench/sim/simulate.hpp"

namespace elbench::experiment {
namespace {

/// Sends each sample to the metrics, the tip's metrics and the trace (where
/// there are any); stops the run when asked to (a throw from here unwinds C++
/// frames only: the schemes call their sink from their own loop, never from
/// CVODE's callbacks).
class FanOut final : public sim::SampleObserver {
 public:
  FanOut(std::array<sim::SampleObserver*, 5> to, const std::atomic<bool>* cancel) : to_(to), cancel_(cancel) {}
  void on_sample(const sim::Sample& s) override {
    if (cancel_ && cancel_->load(std::memory_order_relaxed)) throw Cancelled();
    for (sim::SampleObserver* o : to_) {
      if (o) o->on_sample(s);
    }
  }

 private:
  std::array<sim::SampleObserver*, 5> to_;
  const std::atomic<bool>* cancel_;
};

/// The first logged sample at or after each of kMotionFrames + 1 evenly
/// spaced times of the run.
class MotionRecorder final : public sim::SampleObserver {
 public:
  MotionRecorder(MotionFrames& frames, double duration) : frames_(frames), step_(duration / kMotionFrames) {}
  void on_sample(const sim::Sample& s) override {
    if (s.t + 1e-12 < next_ * step_) return;
    frames_.t.push_back(s.t);
    frames_.q.push_back(s.q);
    frames_.q_ref.push_back(s.q_ref);
    while (next_ * step_ <= s.t + 1e-12) ++next_;
  }

 private:
  MotionFrames& frames_;
  double step_;
  long next_ = 0;
};

}  // namespace

std::vector<scenario::ControllerSpec> select_controllers(const scenario::Scenario& s,
                                                         const std::vector<std::string>& only) {
  if (only.empty()) return s.controllers;
  std::vector<scenario::ControllerSpec> out;
  for (const std::string& name : only) {
    const auto it = std::find_if(s.controllers.begin(), s.controllers.end(),
                                 [&](const scenario::ControllerSpec& c) { return c.name == name; });
    if (it == s.controllers.end()) {
      std::string valid;
      for (const auto& c : s.controllers) valid += (valid.empty() ? "" : ", ") + c.name;
      throw std::invalid_argument("unknown controller '" + name + "'; this scenario has: " + valid);
    }
    out.push_back(*it);
  }
  return out;
}

ControllerRun run_controller(const scenario::Scenario& s, const scenario::ControllerSpec& spec,
                             const std::string& csv_dir, const std::atomic<bool>* cancel,
                             const metrics::TraceSpec& trace_spec, const StopRule& stop) {
  const auto start = std::chrono::steady_clock::now();
  metrics::MetricsPlan plan;
  plan.t0 = s.window_start;
  plan.t1 = s.window_end;
  plan.log_rate = s.simulation.log_rate;
  plan.torque_limit = s.problem.torque_limit;
  plan.bursts = s.bursts;
  for (const auto& p : s.problem.payloads) {  // all of them, t = 0 too: the script's guard
    plan.payload_changes.push_back(p.attach);
    plan.payload_changes.push_back(p.detach);
  }
  metrics::MetricsAccumulator metrics(s.dofs(), std::move(plan));
  std::unique_ptr<metrics::TraceFile> trace;
  std::optional<metrics::DecimatedSamples> traced;
  if (!csv_dir.empty()) {
    trace = metrics::make_trace(trace_spec.format, csv_dir + "/" + spec.name, s.dofs(), spec.law->adaptive_size());
    const double rate = trace_spec.rate > 0 ? std::min(trace_spec.rate, s.simulation.log_rate) : s.simulation.log_rate;
    traced.emplace(*trace, std::lround(s.simulation.log_rate / rate));
  }
  std::optional<metrics::TipMetricsAccumulator> tip;
  if (s.problem.task_bound) tip.emplace(*s.plant->tip(), s.window_start, s.window_end);
  ControllerRun run;
  MotionRecorder motion(run.motion, s.simulation.duration);
  // The watch reads the metrics' sums: it comes after them.
  std::optional<StopWatch> watch;
  if (stop.any()) {
    const long window = sim::LogGrid(s.simulation.log_rate, s.simulation.duration).count_in_window(s.window_start,
                                                                                                  s.window_end);
    watch.emplace(stop, metrics, window, s.window_start, s.window_end);
  }
  FanOut observer({&metrics, tip ? &*tip : nullptr, traced ? &*traced : nullptr, trace_spec.motion ? &motion : nullptr,
                   watch ? &*watch : nullptr},
                  cancel);
  run.name = spec.name;
  run.type = spec.type;
  run.model_payload = spec.model_payload;
  sim::SimulationOptions options = s.simulation;
  if (!spec.integrator.empty()) options.integrator = spec.integrator;
  options.stop_at_violation = options.stop_at_violation || stop.at_violation;
  options.window_start = s.window_start;
  options.window_end = s.window_end;
  run.integrator = options.integrator;
  run.relaxation_unit = spec.law->relaxation_unit();
  try {
    run.result = sim::simulate(*s.plant, *spec.law, s.problem, options, observer);
  } catch (const Cancelled&) {
    throw;
  } catch (const std::exception& e) {  // a law that throws (a plugin's): say which, unless it did (Python's do)
    const std::string what = e.what();
    throw std::runtime_error(what.rfind("controller '", 0) == 0 ? what : "controller '" + spec.name + "': " + what);
  }
  if (trace) trace->close();
  run.metrics = metrics.result(run.result.joint_constraint);  // the per-joint bound figures
  if (tip) run.tip = tip->result();
  run.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return run;
}

}  // namespace elbench::experiment
