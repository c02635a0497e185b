#include "elbench/experiment/build.hpp"

#include "elbench/version.hpp"

namespace elbench::experiment {

const BuildInfo& this_build() {
  static const BuildInfo info{kVersion, kGitCommit, kCompiler, kBuildType};
  return info;
}

std::string build_stamp() { return this_build().version + " " + this_build().commit; }

}  // namespace elbench::experiment
