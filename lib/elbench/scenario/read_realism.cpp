#include "elbench/scenario/read_realism.hpp"

#include <cmath>
#include <string>

#include "elbench/base/units.hpp"
#include "elbench/scenario/node_rules.hpp"

namespace elbench::scenario {
namespace {

/// Sensing and tick-side actuation act at the control ticks: a continuous
/// controller has none, so asking for them there is refused, not ignored.
void require_sampled(const YamlNode& v, const Scenario& s) {
  if (s.simulation.control != sim::ControlMode::sampled) {
    v.fail("acts at the control ticks of a digital controller: it needs simulation.control: sampled");
  }
}

/// A delay in seconds as whole control periods, at most 1000 of them.
int delay_periods(const YamlNode& v, const Scenario& s) {
  require_sampled(v, s);
  const double seconds = nonnegative(v);
  const double rate = s.simulation.control_rate;
  const double periods = seconds * rate;
  const double whole = std::round(periods);
  // A delay written in decimals (0.003 s at 1 kHz) is a whole number of
  // periods up to rounding in its last bits.
  if (std::abs(periods - whole) > 1e-9 * std::max(1.0, whole)) {
    v.fail("must be a whole number of control periods (1/" + describe(rate) + " s), got " + describe(seconds) +
           " s = " + describe(periods) + " periods");
  }
  if (whole > 1000) v.fail("at most 1000 control periods, got " + describe(whole));
  return static_cast<int>(whole);
}

}  // namespace

void read_sensing(const YamlNode& n, Scenario& s) {
  n.expect_keys({"noise_q_deg", "noise_qd_deg_s", "encoder_counts", "velocity", "velocity_cutoff_hz", "delay", "seed"});
  sim::SensingOptions& o = s.problem.sensing;
  const int dofs = s.dofs();
  optional(n, "noise_q_deg", [&](const YamlNode& v) {
    require_sampled(v, s);
    o.noise_q = per_joint(v, dofs, 1 / kDegPerRad, nonnegative, true);
  });
  optional(n, "encoder_counts", [&](const YamlNode& v) {
    require_sampled(v, s);
    const double counts = positive(v);
    if (counts != std::floor(counts) || counts > 1e12) v.fail("must be a whole number of counts per revolution, at most 1e12");
    o.encoder_counts = counts;
  });
  optional(n, "velocity", [&](const YamlNode& v) {
    require_sampled(v, s);
    const std::string t = v.text();
    if (t == "measured") o.velocity = sim::VelocitySource::measured;
    else if (t == "difference") o.velocity = sim::VelocitySource::difference;
    else v.fail("unknown velocity source '" + t + "'; valid: measured, difference");
  });
  optional(n, "noise_qd_deg_s", [&](const YamlNode& v) {
    require_sampled(v, s);
    if (o.velocity == sim::VelocitySource::difference) {
      v.fail("applies to measured velocity only: a difference of positions carries the position noise");
    }
    o.noise_qd = per_joint(v, dofs, 1 / kDegPerRad, nonnegative, true);
  });
  optional(n, "velocity_cutoff_hz", [&](const YamlNode& v) {
    if (o.velocity != sim::VelocitySource::difference) v.fail("filters the difference estimate: it needs velocity: difference");
    const double f = positive(v);
    const double nyquist = s.simulation.control_rate / 2;
    if (f >= nyquist) v.fail("must be below the control rate's Nyquist frequency (" + describe(nyquist) + " Hz), got " + describe(f));
    o.velocity_cutoff = f;
  });
  optional(n, "delay", [&](const YamlNode& v) { o.delay_periods = delay_periods(v, s); });
  optional(n, "seed", [&](const YamlNode& v) {
    const double seed = nonnegative(v);
    if (seed != std::floor(seed) || seed > 9007199254740992.0) v.fail("must be a whole number from 0 to 2^53");
    o.seed = static_cast<std::uint64_t>(seed);
  });
}

void read_actuation(const YamlNode& n, Scenario& s) {
  n.expect_keys({"delay", "rate_limit", "time_constant"});
  sim::ActuationOptions& o = s.problem.actuation;
  optional(n, "delay", [&](const YamlNode& v) { o.delay_periods = delay_periods(v, s); });
  optional(n, "rate_limit", [&](const YamlNode& v) {
    require_sampled(v, s);
    o.rate_limit = per_joint(v, s.dofs(), 1.0, positive, true);
  });
  optional(n, "time_constant", [&](const YamlNode& v) {
    const double tau = nonnegative(v);
    if (tau > 10) v.fail("must be at most 10 s (an actuator, not a thermal process), got " + describe(tau));
    if (tau > 0 && tau < 1e-5) v.fail("must be 0 (no lag) or at least 1e-5 s, got " + describe(tau));
    // Against rk4's step: checked once the controllers' own integrators are
    // known (load_scenario.cpp, rk4_lag_problem).
    o.time_constant = tau;
  });
}

}  // namespace elbench::scenario
