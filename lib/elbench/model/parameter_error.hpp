// The error a plant or controller throws when a parameter breaks its rule.
#pragma once

#include <sstream>
#include <stdexcept>
#include <string>

namespace elbench {

/// Bad user-supplied parameter: `key` names it (e.g. "mass.1"), what() says
/// the rule and the value. The scenario layer adds the file position.
class ParameterError : public std::invalid_argument {
 public:
  ParameterError(std::string key, const std::string& message)
      : std::invalid_argument(message), key_(std::move(key)) {}
  /// Dotted key, relative to the object that was being built.
  const std::string& key() const { return key_; }

 private:
  std::string key_;
};

/// A key no reader asked for (a misspelling): reported at the key itself.
class UnknownKeyError : public ParameterError {
 public:
  using ParameterError::ParameterError;
};

/// A number as messages show it (the stream's default, shortest form).
inline std::string describe(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

/// Throws ParameterError(key, "must be RULE, got VALUE") unless `ok`.
inline void require(bool ok, const std::string& key, const std::string& rule, double value) {
  if (!ok) throw ParameterError(key, "must be " + rule + ", got " + describe(value));
}

}  // namespace elbench
