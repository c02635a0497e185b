// The torque-burst count on synthetic traces whose bursts are known, the
// first of them the case test/count_bursts_test.py gives scripts/count-bursts
// (the same definition, applied to a trace file): both must find 3.
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "elbench/base/units.hpp"
#include "elbench/metrics/burst_counter.hpp"
#include "elbench/metrics/tracking_metrics.hpp"
#include "test_support.hpp"

using namespace elbench;
using test::V2;

namespace {

constexpr double kRate = 1000.0;  // Hz: the log rate of the traces

/// A 2-joint trace at kRate from 0 to `end` s: τ1 = f(t), τ2 = τ1 / 2 and
/// both velocity errors g(t) (deg/s), sent to the counter.
template <class Tau, class Ed>
Vector count(double end, double t0, const std::vector<double>& changes, Tau tau_of, Ed ed_deg_of,
             const metrics::BurstRule& rule = {}) {
  metrics::BurstCounter counter(2, kRate, rule, changes, t0, end);
  for (long k = 0; k <= std::lround(end * kRate); ++k) {
    const double t = static_cast<double>(k) / kRate, tau = tau_of(t), ed = ed_deg_of(t) / kDegPerRad;
    counter.add(t, V2(tau, 0.5 * tau), V2(ed, ed));
  }
  return counter.counts();
}

bool within(double t, double start, double length) { return start <= t && t < start + length; }

}  // namespace

TEST_CASE("three bursts, an early pulse, a payload step and a dip: the script's case", "[metrics][bursts]") {
  // A slow torque (10 sin 0.1t) with 3-ms pulses of 300 N·m at 25, 31.5 and
  // 40.25 s that jump the velocity error by 1.5 deg/s within a millisecond
  // (1500 deg/s², past the 500 of the rule); the same pulse at 12 s, before
  // the window opens at 20 s; an 8 N·m step when a payload attaches at 30 s;
  // and a 10 N·m pulse at 35 s with no velocity jump (a dip). τ2 = τ1 / 2, so
  // joint 2's dip is 5 N·m, not past the threshold of 5.
  const std::vector<double> pulses{25.0, 31.5, 40.25, 12.0};
  const auto tau = [&](double t) {
    double v = 10 * std::sin(0.1 * t) + (t >= 30.0 ? 8.0 : 0.0) + (within(t, 35.0, 0.003) ? 10.0 : 0.0);
    for (double p : pulses) v += within(t, p, 0.003) ? 300.0 : 0.0;
    return v;
  };
  const auto ed = [&](double t) {
    double v = 0.01 * std::sin(0.5 * t);
    for (double p : pulses) v += within(t, p, 0.003) ? 1.5 : 0.0;
    return v;
  };
  const Vector n = count(45.0, 20.0, {30.0, 50.0}, tau, ed);
  CHECK(n[0] == 3.0);
  CHECK(n[1] == 3.0);
  // With the window open from 0 s the pulse at 12 s counts too.
  CHECK(count(45.0, 0.0, {30.0}, tau, ed)[0] == 4.0);
}

TEST_CASE("a burst needs the velocity jump, which may come one sample after the pulse", "[metrics][bursts]") {
  // One 2-ms pulse at 1 s (samples 1.000 and 1.001 s); the velocity error
  // steps by 1 deg/s (1000 deg/s²) at 1.002 s, the sample just after the
  // pulse, as an applied torque moves ė one step later. Without the step it
  // is a dip, not a burst.
  const auto tau = [](double t) { return within(t, 1.0, 0.002) ? 50.0 : 0.0; };
  const auto late = [](double t) { return t >= 1.0015 ? 1.0 : 0.0; };
  CHECK(count(2.0, 0.0, {}, tau, late)[0] == 1.0);
  CHECK(count(2.0, 0.0, {}, tau, [](double) { return 0.0; })[0] == 0.0);
  // Two samples after the pulse (1.003 s) is too late.
  const auto later = [](double t) { return t >= 1.0025 ? 1.0 : 0.0; };
  CHECK(count(2.0, 0.0, {}, tau, later)[0] == 0.0);
  // A step of 0.4 deg/s in 1 ms (400 deg/s²) is below the rule's 500.
  const auto small = [](double t) { return t >= 1.0 ? 0.4 : 0.0; };
  CHECK(count(2.0, 0.0, {}, tau, small)[0] == 0.0);
}

TEST_CASE("pulses closer than the gap are one burst, farther are two", "[metrics][bursts]") {
  const auto two = [](double apart) {
    const auto tau = [=](double t) { return within(t, 1.0, 0.002) || within(t, 1.0 + apart, 0.002) ? 50.0 : 0.0; };
    const auto ed = [=](double t) { return (t >= 1.0 ? 1.0 : 0.0) + (t >= 1.0 + apart ? 1.0 : 0.0); };
    return count(2.0, 0.0, {}, tau, ed)[0];
  };
  // Flagged samples 1.001 and 1.015 s: 14 ms apart, within the 20-ms gap.
  CHECK(two(0.015) == 1.0);
  // 1.001 and 1.030 s: 29 ms apart. The running median (±25 ms) still sees
  // mostly zeros around each pulse, so both stand out.
  CHECK(two(0.030) == 2.0);
}

TEST_CASE("the running median follows steps and ramps: no bursts there", "[metrics][bursts]") {
  // A torque step of 100 N·m with a velocity jump: the centred median flips
  // at the step, so no sample departs from it by more than the threshold.
  const auto ed = [](double t) { return t >= 1.0 ? 5.0 : 0.0; };
  CHECK(count(2.0, 0.0, {}, [](double t) { return t >= 1.0 ? 100.0 : 0.0; }, ed)[0] == 0.0);
  // A ramp of 100 N·m/s departs from its centred median by nothing, from a
  // median clipped at the trace's ends by at most 100 · 0.0125 = 1.25 N·m.
  CHECK(count(2.0, 0.0, {}, [](double t) { return 100.0 * t; }, ed)[0] == 0.0);
}

TEST_CASE("a payload change's guard drops the samples just after it", "[metrics][bursts]") {
  // A pulse at 1.002 s, 2 ms after a payload change at 1 s: inside the 5-ms
  // guard, it is not flagged; with no change listed, or a 1-ms guard, it is.
  const auto tau = [](double t) { return within(t, 1.002, 0.002) ? 50.0 : 0.0; };
  const auto ed = [](double t) { return t >= 1.002 ? 1.0 : 0.0; };
  CHECK(count(2.0, 0.0, {1.0}, tau, ed)[0] == 0.0);
  CHECK(count(2.0, 0.0, {}, tau, ed)[0] == 1.0);
  metrics::BurstRule short_guard;
  short_guard.payload_guard = 0.001;
  CHECK(count(2.0, 0.0, {1.0}, tau, ed, short_guard)[0] == 1.0);
}

TEST_CASE("the accumulator counts bursts only when it knows the log rate", "[metrics][bursts]") {
  sim::Sample s(1, 0);
  s.q.setZero();
  s.q_ref.setZero();
  s.qd_ref.setZero();
  s.b.setOnes();
  metrics::MetricsAccumulator known(1, 0.0, 2.0, kRate), unknown(1, 0.0, 2.0);
  for (long k = 0; k <= 2000; ++k) {
    s.t = static_cast<double>(k) / kRate;
    s.tau[0] = within(s.t, 1.0, 0.002) ? 50.0 : 0.0;
    s.qd[0] = s.t >= 1.0 ? 0.1 : 0.0;  // rad/s: 100 rad/s² at the step
    known.on_sample(s);
    unknown.on_sample(s);
  }
  const sim::ConstraintVerdict kept{true, 0.0, -1, Vector::Zero(1), Vector::Zero(1), 0};
  const auto a = known.result(kept), b = unknown.result(kept);
  CHECK(a.available(metrics::bursts));
  CHECK(a[metrics::bursts][0] == 1.0);
  CHECK_FALSE(b.available(metrics::bursts));
}
