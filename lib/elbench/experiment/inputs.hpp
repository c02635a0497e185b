// What a study's results depend on, and their one fingerprint. The CLI and
// Python key sweeps, tune journals and suite cells by identity(), so a
// result on disk is reused only where every input it came from is the same.
#pragma once

#include <string>
#include <vector>

namespace elbench::experiment {

/// Everything a result depends on besides its cell (the law, the replica).
struct Inputs {
  std::string scenario_text;      ///< the scenario file's text, as read
  std::string scenario_file;      ///< where it was read: it resolves the plant's file; not itself an input
  std::vector<std::string> sets;  ///< the --set overrides, in order
  /// Parts registered from outside the library that a result may use: the
  /// SHA-256 of each --plugin file, the name of each law registered from
  /// Python. Empty for the library's own parts, so the CLI and Python agree.
  std::vector<std::string> registered;
};

/// The SHA-256 (hex) of the inputs: the scenario's tree after its overrides
/// (scenario::effective_text: not its comments or layout), the bytes of its
/// plant's file (a URDF), the parts registered from outside,
/// elbench's version and build. Not the scenario's path: one file named two
/// ways (x.yaml, ./x.yaml) is one scenario. Throws ScenarioError for a
/// scenario that does not load.
std::string identity(const Inputs& inputs);

/// The identity of one part of a study (`what` "law", "cell", …, called
/// `name`) under the study's `identity`: a tune's journal for one law.
std::string identity_of(const std::string& identity, const std::string& what, const std::string& name);

}  // namespace elbench::experiment
