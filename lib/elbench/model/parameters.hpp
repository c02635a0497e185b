// Named parameters of a plant or a controller, read once with defaults and
// rules; unknown names rejected. The scenario layer fills them from YAML.
#pragma once

#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "elbench/model/joint_types.hpp"
#include "elbench/model/parameter_error.hpp"

namespace elbench {

/// One value as the user wrote it: numbers (one or a list), or text.
struct ParameterValue {
  std::vector<double> numbers;  ///< finite numbers; empty for text
  std::string text;             ///< the scalar as written (also set for one number)
  bool is_text = false;         ///< not a finite number: a name such as "consistent"
};

/// Key (dotted for nested mappings, e.g. "disturbance.amplitude") → value.
using ParameterValues = std::map<std::string, ParameterValue>;

/// The rule a number must satisfy.
enum class Rule { positive, nonnegative, finite };

/// Reads each parameter once with its default and rule; a plant's or a
/// controller's reader asks for exactly the keys it knows, so whatever is
/// left is a misspelt or foreign key (reject_unused). Errors are
/// ParameterError with the key ("eta", "eta.3"), never a silent default.
class ParameterReader {
 public:
  explicit ParameterReader(ParameterValues values = {}) : values_(std::move(values)) {}

  /// One number.
  double scalar(const std::string& key, double fallback, Rule rule);
  /// A list of `size` numbers, or one number broadcast to all (e.g. η);
  /// `each` names what one number stands for in `elbench gains`.
  std::vector<double> scalar_or_list(const std::string& key, int size, double fallback, Rule rule,
                                     const std::string& each = "per joint");
  /// A list of exactly `size` numbers (`fallback` when absent).
  std::vector<double> list(const std::string& key, const std::vector<double>& fallback, Rule rule);
  /// A vector of `size` numbers, one per joint, or one number for every
  /// joint (`fallback` fills each).
  Vector per_joint(const std::string& key, int size, double fallback, Rule rule);
  /// per_joint with a default that comes from elsewhere (the plant's limits),
  /// described as `fallback_text`; absent and without one, a ParameterError
  /// asks for the key.
  Vector per_joint_or(const std::string& key, int size, const std::optional<Vector>& fallback,
                      const std::string& fallback_text, Rule rule);
  /// One of `allowed` names; `what` names the kind in the message ("variant").
  std::string choice(const std::string& key, const std::string& fallback, const std::vector<std::string>& allowed,
                     const std::string& what);
  /// A name or path as written (`fallback` when absent); a list is an error.
  std::string text(const std::string& key, const std::string& fallback);
  /// Every number of a mapping `key` ({NAME: value, ...}, read as the keys
  /// "key.NAME"), by NAME; empty when absent.
  std::map<std::string, double> scalars_under(const std::string& key, Rule rule);
  /// The same for lists of exactly `size` numbers ({NAME: [a, b, ...]}).
  std::map<std::string, std::vector<double>> lists_under(const std::string& key, std::size_t size, Rule rule);
  /// Whether the user gave `key` (it then counts as known).
  bool has(const std::string& key);
  /// Every value given, each then counting as known: for a part that
  /// checks its parameters itself (a controller written in Python).
  const ParameterValues& take_all();

  /// Throws ParameterError for the first key no read asked for.
  void reject_unused() const;

  /// A key read, and its default as text.
  struct Asked {
    std::string key, fallback;
  };
  /// Every key the reads asked for, in order, with its default: what a
  /// part accepts, listed by `elbench gains`.
  const std::vector<Asked>& asked() const { return asked_; }

 private:
  const ParameterValue* numeric(const std::string& key);
  /// The NAMEs of the keys "key.NAME"; a value at `key` itself is refused
  /// as not a mapping of names to `what`.
  std::vector<std::string> names_under(const std::string& key, const std::string& what);

  ParameterValues values_;
  std::set<std::string> known_;
  std::vector<Asked> asked_;
};

}  // namespace elbench
