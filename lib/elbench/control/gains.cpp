#include "elbench/control/gains.hpp"

#include <cmath>

namespace elbench::control {
namespace {

void check(const std::string& key, double v, Rule rule) {
  const bool ok = std::isfinite(v) && (rule == Rule::positive ? v > 0 : v >= 0);
  if (!ok) throw ParameterError(key, std::string("must be ") + (rule == Rule::positive ? "> 0" : ">= 0") + ", got " + describe(v));
}

}  // namespace

double GainReader::scalar(const std::string& key, double fallback, Rule rule) {
  known_.insert(key);
  const auto it = values_.find(key);
  if (it == values_.end()) return fallback;
  if (it->second.size() != 1) {
    throw ParameterError(key, "must be one number, got a list of " + std::to_string(it->second.size()));
  }
  check(key, it->second[0], rule);
  return it->second[0];
}

std::vector<double> GainReader::scalar_or_list(const std::string& key, int size, double fallback, Rule rule) {
  return list(key, size, fallback, rule, /*broadcast=*/true);
}

std::vector<double> GainReader::list(const std::string& key, int size, double fallback, Rule rule,
                                     bool broadcast) {
  known_.insert(key);
  const auto it = values_.find(key);
  if (it == values_.end()) return std::vector<double>(size, fallback);
  const std::vector<double>& v = it->second;
  if (broadcast && v.size() == 1) {
    check(key, v[0], rule);
    return std::vector<double>(size, v[0]);
  }
  if (static_cast<int>(v.size()) != size) {
    throw ParameterError(key, "must be a list of " + std::to_string(size) + (broadcast ? " numbers or one number" : " numbers") +
                                  ", got " + std::to_string(v.size()));
  }
  for (int i = 0; i < size; ++i) check(key + "." + std::to_string(i), v[i], rule);
  return v;
}

void GainReader::reject_unused() const {
  for (const auto& [key, value] : values_) {
    if (known_.count(key)) continue;
    std::string valid;
    for (const auto& k : known_) valid += (valid.empty() ? "" : ", ") + k;
    throw ParameterError(key, "unknown key; valid keys: " + valid);
  }
}

}  // namespace elbench::control
