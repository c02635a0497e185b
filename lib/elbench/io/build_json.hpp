// The build's part of every provenance a result file carries.
#pragma once

#include <nlohmann/json.hpp>

#include "elbench/experiment/build.hpp"

namespace elbench::io {

/// {"version", "git", "compiler", "build_type"} of this library.
inline nlohmann::json build_json() {
  const experiment::BuildInfo& b = experiment::this_build();
  return {{"version", b.version}, {"git", b.commit}, {"compiler", b.compiler}, {"build_type", b.build_type}};
}

}  // namespace elbench::io
