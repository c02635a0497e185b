// The inertia remedies of a URDF plant (model/link_inertia.hpp) as inspect's
// and check's flags, spelt as the scenario's keys.
#pragma once

#include "cli_support.hpp"
#include "elbench/model/link_inertia.hpp"

namespace elbench::cli {

/// --allow-inconsistent-inertia, --balance-inertia, --bound-mass,
/// --bound-inertia and --link-inertia.
po::options_description inertia_options();

/// What the flags ask for; a malformed value is a UsageError.
model::InertiaRemedies inertia_remedies(const po::variables_map& vm);

}  // namespace elbench::cli
