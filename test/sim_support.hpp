// What the simulator's tests share: a recorder of every log sample, and a
// problem at rest whose bound never binds.
#pragma once

#include <vector>

#include "elbench/sim/problem.hpp"
#include "elbench/sim/sample.hpp"

namespace elbench::test {

/// Keeps every sample (tests only: runs here are short).
struct Recorder final : sim::SampleObserver {
  std::vector<sim::Sample> samples;
  void on_sample(const sim::Sample& s) override { samples.push_back(s); }
};

/// At rest at q0, tracking q0, with a bound that never binds.
inline sim::Problem wide_problem(const Vector& q0) {
  const auto n = q0.size();
  sim::Problem p;
  p.initial = {q0, Vector::Zero(n)};
  p.reference = sim::ReferenceTrajectory(q0, {});
  p.bound = {Vector::Constant(n, 10), Vector::Constant(n, 10), Vector::Zero(n)};
  return p;
}

}  // namespace elbench::test
