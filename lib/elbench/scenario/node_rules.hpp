// The rules a scenario's nodes are read with, shared by the section readers:
// signs, optional keys, per-joint lists. Each failure names the node.
#pragma once

#include "elbench/model/joint_types.hpp"
#include "elbench/model/parameter_error.hpp"
#include "elbench/scenario/yaml_node.hpp"

namespace elbench::scenario {

inline double positive(const YamlNode& n) {
  const double v = n.number();
  if (v <= 0) n.fail("must be > 0, got " + describe(v));
  return v;
}

inline double nonnegative(const YamlNode& n) {
  const double v = n.number();
  if (v < 0) n.fail("must be >= 0, got " + describe(v));
  return v;
}

/// Applies `read` to the child `key` when present.
template <class Read>
void optional(const YamlNode& map, const char* key, Read&& read) {
  if (auto n = map.find(key)) read(*n);
}

/// A list of n numbers (one number broadcast when `broadcast`), each
/// checked by `rule` and scaled: per-joint keys of the scenario.
inline Vector per_joint(const YamlNode& v, int n, double scale, double (*rule)(const YamlNode&) = nullptr,
                        bool broadcast = false) {
  Vector out(n);
  if (broadcast && !v.is_sequence()) {
    out.setConstant(rule ? rule(v) : v.number());
  } else {
    v.numbers(static_cast<std::size_t>(n));
    const auto e = v.elements();
    for (int i = 0; i < n; ++i) out[i] = rule ? rule(e[static_cast<std::size_t>(i)]) : e[static_cast<std::size_t>(i)].number();
  }
  return out * scale;
}

}  // namespace elbench::scenario
