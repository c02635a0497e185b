// --plugin FILE: shared libraries that register parts before a scenario is read.
#pragma once

#include <string>
#include <vector>

namespace elbench::cli {

/// Loads each plugin and runs its registration, in order. Throws UsageError
/// (exit 2) for a file that cannot be loaded, one without the entry point,
/// one built for another elbench or plugin interface, or one whose parts
/// clash with registered names.
void load_plugins(const std::vector<std::string>& files);

}  // namespace elbench::cli
