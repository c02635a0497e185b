// Named controller gains read with defaults and rules, unknown names rejected.
#pragma once

#include <map>
#include <set>
#include <string>
#include <vector>

#include "elbench/model/joint_types.hpp"
#include "elbench/model/parameter_error.hpp"

namespace elbench::control {

/// Gains as the user wrote them: key → one number or a list.
using GainValues = std::map<std::string, std::vector<double>>;

/// The rule a gain must satisfy.
enum class Rule { positive, nonnegative };

/// Reads each gain once with its default and rule; a controller's
/// constructor asks for exactly the keys it knows, so whatever is left over
/// is a misspelt or foreign key (reject_unused). Errors are ParameterError
/// with the key ("eta", "eta.3"), never a silent default.
class GainReader {
 public:
  explicit GainReader(GainValues values) : values_(std::move(values)) {}

  /// One number.
  double scalar(const std::string& key, double fallback, Rule rule);

  /// A list of `size` numbers, or one number broadcast to all (e.g. η).
  std::vector<double> scalar_or_list(const std::string& key, int size, double fallback, Rule rule);

  /// A list of N numbers, one per joint (`fallback` fills every joint).
  template <int N>
  Vec<N> per_joint(const std::string& key, double fallback, Rule rule) {
    const std::vector<double> v = list(key, N, fallback, rule, /*broadcast=*/false);
    return Eigen::Map<const Vec<N>>(v.data());
  }

  /// Throws ParameterError for the first key no read asked for.
  void reject_unused() const;

 private:
  std::vector<double> list(const std::string& key, int size, double fallback, Rule rule, bool broadcast);

  GainValues values_;
  std::set<std::string> known_;
};

}  // namespace elbench::control
