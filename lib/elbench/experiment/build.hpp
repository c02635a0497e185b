// What this library is and how it was built: the one reader of the
// generated version.hpp, for every provenance, fingerprint and cell key.
// (plugin.hpp's stamp is the other, by design: a plugin carries the commit
// of the headers it was compiled against, which the loader compares with
// this_build().)
#pragma once

#include <string>

namespace elbench::experiment {

struct BuildInfo {
  std::string version;     ///< the project's version, e.g. "0.9.0"
  std::string commit;      ///< the git commit it was built from ("unknown" outside a checkout)
  std::string compiler;    ///< e.g. "GNU 12.2.0"
  std::string build_type;  ///< CMake's, e.g. "Release"
};

const BuildInfo& this_build();

/// "VERSION COMMIT": the part of the build a result depends on, in every
/// fingerprint and cell key (a rebuild at another commit reruns).
std::string build_stamp();

}  // namespace elbench::experiment
