#include "elbench/model/parameters.hpp"

#include <cmath>

namespace elbench {
namespace {

void check(const std::string& key, double v, Rule rule) {
  switch (rule) {
    case Rule::positive:
      if (!(v > 0)) throw ParameterError(key, "must be > 0, got " + describe(v));
      return;
    case Rule::nonnegative:
      if (!(v >= 0)) throw ParameterError(key, "must be >= 0, got " + describe(v));
      return;
    case Rule::finite: return;  // every number read is finite already
  }
}

}  // namespace

const ParameterValue* ParameterReader::numeric(const std::string& key) {
  known_.insert(key);
  const auto it = values_.find(key);
  if (it == values_.end()) return nullptr;
  if (it->second.is_text) throw ParameterError(key, "must be a finite number, got '" + it->second.text + "'");
  return &it->second;
}

double ParameterReader::scalar(const std::string& key, double fallback, Rule rule) {
  asked_.push_back({key, describe(fallback)});
  const ParameterValue* v = numeric(key);
  if (!v) return fallback;
  if (v->numbers.size() != 1) {
    throw ParameterError(key, "must be one number, got a list of " + std::to_string(v->numbers.size()));
  }
  check(key, v->numbers[0], rule);
  return v->numbers[0];
}

std::vector<std::string> ParameterReader::names_under(const std::string& key, const std::string& what) {
  if (values_.count(key)) {
    known_.insert(key);
    throw ParameterError(key, "must be a mapping of names to " + what + " ({name: value, ...})");
  }
  std::vector<std::string> names;
  const std::string prefix = key + ".";
  for (auto it = values_.lower_bound(prefix); it != values_.end() && it->first.compare(0, prefix.size(), prefix) == 0;
       ++it) {
    names.push_back(it->first.substr(prefix.size()));
  }
  return names;
}

std::map<std::string, double> ParameterReader::scalars_under(const std::string& key, Rule rule) {
  std::map<std::string, double> out;
  for (const std::string& name : names_under(key, "numbers")) {
    out[name] = scalar(key + "." + name, 0.0, rule);
    asked_.pop_back();  // the mapping's entries are the user's, not defaults
  }
  asked_.push_back({key, "{} (a mapping of names to numbers)"});
  return out;
}

std::map<std::string, std::vector<double>> ParameterReader::lists_under(const std::string& key, std::size_t size,
                                                                        Rule rule) {
  std::map<std::string, std::vector<double>> out;
  for (const std::string& name : names_under(key, "lists of " + std::to_string(size) + " numbers")) {
    out[name] = list(key + "." + name, std::vector<double>(size, 0.0), rule);
    asked_.pop_back();
  }
  asked_.push_back({key, "{} (a mapping of names to lists of " + std::to_string(size) + " numbers)"});
  return out;
}

std::vector<double> ParameterReader::scalar_or_list(const std::string& key, int size, double fallback, Rule rule,
                                                    const std::string& each) {
  asked_.push_back({key, describe(fallback) + " " + each});
  const ParameterValue* v = numeric(key);
  if (!v) return std::vector<double>(static_cast<std::size_t>(size), fallback);
  if (v->numbers.size() == 1) {
    check(key, v->numbers[0], rule);
    return std::vector<double>(static_cast<std::size_t>(size), v->numbers[0]);
  }
  if (static_cast<int>(v->numbers.size()) != size) {
    throw ParameterError(key, "must be a list of " + std::to_string(size) + " numbers or one number, got " +
                                  std::to_string(v->numbers.size()));
  }
  for (int i = 0; i < size; ++i) check(key + "." + std::to_string(i), v->numbers[static_cast<std::size_t>(i)], rule);
  return v->numbers;
}

std::vector<double> ParameterReader::list(const std::string& key, const std::vector<double>& fallback, Rule rule) {
  std::string shown;
  for (const double x : fallback) shown += (shown.empty() ? "[" : ", ") + describe(x);
  asked_.push_back({key, shown + "]"});
  const ParameterValue* v = numeric(key);
  if (!v) return fallback;
  if (v->numbers.size() != fallback.size()) {
    throw ParameterError(key, "must be a list of " + std::to_string(fallback.size()) + " numbers, got " +
                                  std::to_string(v->numbers.size()));
  }
  for (std::size_t i = 0; i < v->numbers.size(); ++i) check(key + "." + std::to_string(i), v->numbers[i], rule);
  return v->numbers;
}

Vector ParameterReader::per_joint(const std::string& key, int size, double fallback, Rule rule) {
  const std::vector<double> v = scalar_or_list(key, size, fallback, rule);  // one number: every joint
  return Eigen::Map<const Vector>(v.data(), size);
}

Vector ParameterReader::per_joint_or(const std::string& key, int size, const std::optional<Vector>& fallback,
                                     const std::string& fallback_text, Rule rule) {
  if (numeric(key)) {
    Vector v = per_joint(key, size, 0.0, rule);
    asked_.back().fallback = fallback_text;
    return v;
  }
  asked_.push_back({key, fallback_text});
  if (!fallback || fallback->size() != size) {
    throw ParameterError(key, "has no default on this plant (" + fallback_text + "): give " + std::to_string(size) +
                                  " numbers, one per joint, or one for every joint");
  }
  for (int i = 0; i < size; ++i) check(key + "." + std::to_string(i), (*fallback)[i], rule);
  return *fallback;
}

std::string ParameterReader::choice(const std::string& key, const std::string& fallback,
                                    const std::vector<std::string>& allowed, const std::string& what) {
  std::string options;
  for (const auto& a : allowed) options += (options.empty() ? "" : ", ") + a;
  asked_.push_back({key, fallback + " (one of " + options + ")"});
  known_.insert(key);
  const auto it = values_.find(key);
  if (it == values_.end()) return fallback;
  for (const auto& a : allowed) {
    if (it->second.text == a) return a;
  }
  std::string valid;
  for (const auto& a : allowed) valid += (valid.empty() ? "" : ", ") + a;
  throw ParameterError(key, "unknown " + what + " '" + it->second.text + "'; valid " + what + "s: " + valid);
}

std::string ParameterReader::text(const std::string& key, const std::string& fallback) {
  asked_.push_back({key, fallback.empty() ? "none" : fallback});
  known_.insert(key);
  const auto it = values_.find(key);
  if (it == values_.end()) return fallback;
  if (it->second.text.empty()) throw ParameterError(key, "must be a name, got a list");
  return it->second.text;
}

bool ParameterReader::has(const std::string& key) {
  known_.insert(key);
  return values_.count(key) > 0;
}

const ParameterValues& ParameterReader::take_all() {
  for (const auto& entry : values_) known_.insert(entry.first);
  return values_;
}

void ParameterReader::reject_unused() const {
  for (const auto& [key, value] : values_) {
    if (known_.count(key)) continue;
    std::string valid;
    for (const auto& k : known_) valid += (valid.empty() ? "" : ", ") + k;
    throw UnknownKeyError(key, "unknown key; valid keys: " + valid);
  }
}

}  // namespace elbench
